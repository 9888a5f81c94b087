"""A stock Triton client (tritonclient, http and grpc) driving the server's Open Inference Protocol endpoints.

Run by tests/integration/test_oip.py with the separate .venv-oip interpreter (tritonclient pins a
protobuf older than ours, so it lives in its own environment, as it would for a user):

    python oip_client.py URL GRPC_TARGET INPUTS.npz OUT.npz [TOKEN]

INPUTS.npz holds images [N,3,H,W] uint8, lidar2img [N,4,4] float32, view_mask [N] bool. Writes the labels
and confidence each protocol returned, and the probe results, to OUT.npz / OUT.json.
"""

import json
import sys

import numpy as np
import tritonclient.grpc as grpcclient
import tritonclient.http as httpclient
from tritonclient.utils import InferenceServerException


def main() -> None:
    url, target, inputs_path, out_path = sys.argv[1:5]
    token = sys.argv[5] if len(sys.argv) > 5 else ""
    headers = {"Authorization": f"Bearer {token}"} if token else None
    data = np.load(inputs_path)
    report: dict = {}
    arrays: dict = {}
    for proto, mod, client in (("http", httpclient, httpclient.InferenceServerClient(url.split("://", 1)[1])),
                               ("grpc", grpcclient, grpcclient.InferenceServerClient(target))):
        r = report[proto] = {}
        r["live"] = client.is_server_live()
        r["ready"] = client.is_server_ready()
        r["model_ready"] = client.is_model_ready("m2occ")
        r["other_model_ready"] = client.is_model_ready("nope")
        meta = client.get_server_metadata()
        r["server_metadata"] = meta if isinstance(meta, dict) else {"name": meta.name, "extensions": list(meta.extensions)}
        mm = client.get_model_metadata("m2occ")
        r["model_metadata"] = mm if isinstance(mm, dict) else {
            "name": mm.name, "inputs": [{"name": t.name, "datatype": t.datatype, "shape": list(t.shape)} for t in mm.inputs]}
        ins = []
        for name, dtype in (("images", "UINT8"), ("lidar2img", "FP32"), ("view_mask", "BOOL")):
            t = mod.InferInput(name, list(data[name].shape), dtype)
            t.set_data_from_numpy(data[name])
            ins.append(t)
        outs = [mod.InferRequestedOutput("labels"), mod.InferRequestedOutput("confidence")]
        res = client.infer("m2occ", ins, outputs=outs, headers=headers, request_id="oip-1",
                           parameters={"vehicle_id": "veh-oip", "frame_id": f"{proto}-1"})
        arrays[f"{proto}_labels"] = res.as_numpy("labels")
        arrays[f"{proto}_confidence"] = res.as_numpy("confidence")
        if proto == "http":  # JSON tensors too (no binary extension), outputs not named: all of them
            t = [mod.InferInput(n, list(data[n].shape), d) for n, d in (("images", "UINT8"), ("lidar2img", "FP32"),
                                                                         ("view_mask", "BOOL"))]
            for x, n in zip(t, ("images", "lidar2img", "view_mask"), strict=True):
                x.set_data_from_numpy(data[n], binary_data=False)
            res = client.infer("m2occ", t, headers=headers)
            arrays["http_json_labels"] = res.as_numpy("labels")
        try:  # an error must come back as a clean exception carrying the server's message
            bad = mod.InferInput("images", [1, 2, 3], "UINT8")
            bad.set_data_from_numpy(np.zeros((1, 2, 3), np.uint8))
            client.infer("m2occ", [bad], headers=headers)
            r["error"] = None
        except InferenceServerException as exc:
            r["error"] = {"message": exc.message(), "status": str(exc.status())}
    np.savez(out_path, **arrays)
    with open(out_path + ".json", "w") as f:
        json.dump(report, f)


if __name__ == "__main__":
    main()
