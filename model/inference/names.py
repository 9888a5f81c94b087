"""The names of the inference runtimes and precisions, free of torch imports (the command line's choices).

``m2occ.model.inference.runtime`` builds them; ``m2occ.model.jobs.options`` and ``m2occ ... --help`` offer them without
importing torch.
"""

RUNTIMES = ("auto", "eager", "compile", "openvino", "onnxruntime")  # auto: measured (m2occ.model.inference.autoselect)
PRECISIONS = ("auto", "fp32", "bf16", "int8")  # auto: the fastest within the accuracy bound (m2occ.model.inference.autoselect)
# What each runtime computes in (PRECISIONS without "auto").
RUNTIME_PRECISIONS: dict[str, tuple[str, ...]] = {
    "eager": ("fp32", "bf16"), "compile": ("fp32", "bf16"), "openvino": ("fp32", "bf16", "int8"),
    "onnxruntime": ("fp32",),
}
