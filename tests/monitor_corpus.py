"""The corpus of hostile fleet samples: what a publisher holding a role's certificate could send to the monitor.
Each is rejected with a reason and changes nothing (tests/unit/test_monitor_samples.py checks them on the
aggregate, tests/integration/test_zenoh_security.py through the real router). A case a fuzz run finds joins here."""

from __future__ import annotations

import json

GOOD = {"instance": "m2occ-serve-a", "boot": "0a1b2c3d", "partition": 0, "partitions": 16, "seq": 0,
        "frames": [{"vehicle": "veh-legit-1", "frame_id": "f-0", "timestamp_us": 1, "missing": ["CAM_FRONT"]}]}


def _next(seq: int, **over) -> dict:
    return {**json.loads(json.dumps(GOOD)), "seq": seq, **over}


HOSTILE = {
    "depth": b"[" * 100_000,
    "depth-object": b'{"frames": ' + b"[" * 50_000 + b"]" * 50_000 + b"}",
    "size": json.dumps({**GOOD, "pad": "x" * 300_000}).encode(),
    "json": b"\xff\xfe not json",
    "type": b"[1, 2, 3]",
    "huge seq": json.dumps(_next(10**18)).encode(),
    "negative seq": json.dumps(_next(-1)).encode(),
    "huge partition": json.dumps(_next(1, partition=2**70)).encode(),
    "partition past partitions": json.dumps(_next(1, partition=16)).encode(),
    "quote in vehicle": json.dumps(_next(1, frames=[{"vehicle": 'veh"} 999\nx', "missing": []}])).encode(),
    "newline in camera": json.dumps(_next(1, frames=[{"vehicle": "v", "missing": ['CAM"\nx 1']}])).encode(),
    "non-ascii vehicle": json.dumps(_next(1, frames=[{"vehicle": "vé", "missing": []}])).encode(),
    "quote in instance": json.dumps(_next(1, instance='svc"a')).encode(),
    "bool seq": json.dumps(_next(True)).encode(),
    "float timestamp": json.dumps(_next(1, frames=[{"vehicle": "v", "timestamp_us": 1.5, "missing": []}])).encode(),
    "NaN": json.dumps(_next(1, frames=[{"vehicle": "v", "missing": []}])).replace('"seq": 1', '"seq": NaN').encode(),
    "Infinity timestamp": b'{"frames": [{"vehicle": "v", "missing": [], "timestamp_us": Infinity}]}',
    "forged level": json.dumps(_next(1, frames=[{"vehicle": "v", "missing": [], "level": "FINE"}])).encode(),
}
