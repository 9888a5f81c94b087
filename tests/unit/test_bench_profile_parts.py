"""tests/bench/bench_paper_profile.py: every runtime's node names land in the part of the network they compute."""

from __future__ import annotations

import pytest

from tests.bench.bench_paper_profile import part_of


@pytest.mark.parametrize(("name", "part"), [
    ("M2Occ.backbone.resnet.layer3.4.conv2", "backbone.resnet"),  # eager: the module path
    ("/backbone/resnet/layer3/layer3.6/conv2/DeformConv", "backbone.resnet"),  # ONNX Runtime
    ("DeformableConvolution_12", "backbone.resnet"),  # OpenVINO's DCNv2, named after no module
    ("/backbone/fpn/inner_blocks.0/inner_blocks.0.0/Conv_output_0_nchwc", "backbone.fpn"),
    ("feat_0_nchwc", "backbone.fpn"),  # ONNX Runtime's fused FPN output conv, named after the graph's output
    ("/encoders.1/layers.0/attn/GridSample", "encoders.1"),
    ("/head/final_conv/final_conv.0/Conv", "head"),
    ("/Softmax", "other (normalisation, glue)"),
])
def test_a_node_is_counted_to_the_part_it_computes(name: str, part: str) -> None:
    assert part_of(name) == part
