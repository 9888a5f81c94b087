"""The Prometheus alert rules (m2occ.monitor.alerts): the shipped file is the defaults' rendering, and
``promtool test rules`` (Prometheus' own rule tester) passes with cases on both sides of every threshold."""

from __future__ import annotations

import shutil
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest
import yaml

from m2occ.monitor.alerts import AlertSettings, render, rule_groups

RULES = Path(__file__).resolve().parents[2] / "deploy" / "prometheus"


def test_the_shipped_rules_are_the_defaults_rendering():
    assert (RULES / "alerts.yml").read_text() == render(AlertSettings())


def test_every_rule_has_cases_that_fire_and_cases_that_do_not():
    rules = [r["alert"] for g in rule_groups()["groups"] for r in g["rules"]]
    tests = yaml.safe_load((RULES / "alerts_test.yml").read_text())["tests"]
    cases = [c for t in tests for c in t["alert_rule_test"]]
    fire = Counter(c["alertname"] for c in cases if c["exp_alerts"])
    quiet = Counter(c["alertname"] for c in cases if not c["exp_alerts"])
    assert all(fire[r] >= 1 and quiet[r] >= 1 for r in rules), (fire, quiet)
    for g in rule_groups()["groups"]:
        for r in g["rules"]:  # every alert names what it is about
            assert r["labels"]["severity"] in ("page", "ticket")
            assert "$labels." in r["annotations"]["summary"] and "$labels." in r["annotations"]["description"]


@pytest.mark.skipif(shutil.which("promtool") is None,
                    reason="promtool (Debian's prometheus package) is not installed; scripts/setup.sh installs it as root")
def test_promtool_passes_the_rule_tests():
    out = subprocess.run(["promtool", "test", "rules", "alerts_test.yml"], cwd=RULES, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-2000:]
    check = subprocess.run(["promtool", "check", "rules", "alerts.yml"], cwd=RULES, capture_output=True, text=True)
    assert check.returncode == 0 and "11 rules found" in check.stdout, check.stdout


def test_the_command_renders_other_thresholds_and_refuses_a_bad_share(tmp_path):
    out = tmp_path / "rules.yml"
    cmd = [sys.executable, "-m", "m2occ.cli", "alert-rules", "--out", str(out), "--dropout-share", "0.35",
           "--stale-after", "90s"]
    assert subprocess.run(cmd, capture_output=True, text=True).returncode == 0
    groups = yaml.safe_load(out.read_text())["groups"]
    dropout = next(r for g in groups for r in g["rules"] if r["alert"] == "M2OccCameraDropout")
    assert "> 0.35" in dropout["expr"] and "[90s]" in out.read_text()
    bad = subprocess.run([sys.executable, "-m", "m2occ.cli", "alert-rules", "--dropout-share", "1.5"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "--dropout-share" in bad.stderr and len(bad.stderr.strip().splitlines()) == 1
