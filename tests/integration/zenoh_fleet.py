"""The fleet's Zenoh side as it is deployed, for tests: certificates made by deploy/zenoh/make_certs.py, the router
process of deploy/zenoh/router.py with the shipped router.json5 (mutual TLS, the access control), client sessions
of each role. Loopback only."""

from __future__ import annotations

import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

from m2occ.fleet.zenoh import ZenohTLS

REPO = Path(__file__).resolve().parents[2]
ROUTER = REPO / "deploy" / "zenoh" / "router.py"
MAKE_CERTS = REPO / "deploy" / "zenoh" / "make_certs.py"
# The common names the shipped router.json5's access control names (its "m2occ zenoh-acl" line)
INSTANCE_CN, MONITOR_CN, ROS2_READER_CN = "m2occ-serve", "m2occ-monitor", "ros2-reader"
# the shipped router.json5: m2occ-serve is a pool (instance ids m2occ-serve-*), m2occ-a one instance of its own
OWN_INSTANCE_CN = "m2occ-a"


@dataclass(frozen=True)
class FleetPKI:
    """A fleet CA's certificates (``fleet``) and a second CA's (``other``), both made by make_certs.py."""

    fleet: Path
    other: Path

    def tls(self, cn: str, folder: Path | None = None) -> ZenohTLS:
        """The mTLS material of the certificate ``cn`` (in ``folder``, default the fleet's), trusting the fleet CA."""
        d = folder or self.fleet
        return ZenohTLS(str(self.fleet / "ca.pem"), str(d / f"{cn}.pem"), str(d / f"{cn}-key.pem"))

    def env(self, cn: str) -> dict[str, str]:
        """The service's M2OCC_ZENOH_TLS_* variables for the certificate ``cn``."""
        return tls_env(self.tls(cn))

    def flags(self, cn: str) -> list[str]:
        """The monitor's --zenoh-tls-* flags for the certificate ``cn``."""
        return tls_flags(self.tls(cn))


def tls_env(t: ZenohTLS) -> dict[str, str]:
    """The service's M2OCC_ZENOH_TLS_* variables for the mTLS material ``t``."""
    return {"M2OCC_ZENOH_TLS_ROOT_CA": t.root_ca, "M2OCC_ZENOH_TLS_CERT": t.cert, "M2OCC_ZENOH_TLS_KEY": t.key}


def tls_flags(t: ZenohTLS) -> list[str]:
    """The monitor's --zenoh-tls-* flags for the mTLS material ``t``."""
    return ["--zenoh-tls-root-ca", t.root_ca, "--zenoh-tls-cert", t.cert, "--zenoh-tls-key", t.key]


def make_pki(folder: Path, extra: tuple[str, ...] = ("nobody",)) -> FleetPKI:
    """Run make_certs.py: the fleet CA with the router (127.0.0.1, localhost), one certificate per role and the
    ``extra`` names (no role), and another CA with a monitor certificate of the same common name."""
    def make(out: Path, ca_name: str, *names: str, no_role: tuple[str, ...] = ()) -> None:
        subprocess.run([sys.executable, str(MAKE_CERTS), str(out), "--router", "127.0.0.1", "--router", "localhost",
                        "--ca-name", ca_name, "--instances", INSTANCE_CN, OWN_INSTANCE_CN, "--monitors", *names,
                        *(["--no-role", *no_role] if no_role else [])], check=True, capture_output=True)

    make(folder / "fleet", "m2occ fleet CA", MONITOR_CN, ROS2_READER_CN, no_role=extra)
    make(folder / "other", "m2occ other fleet CA", MONITOR_CN)
    return FleetPKI(folder / "fleet", folder / "other")


def expired(pki: FleetPKI, cn: str, out: Path) -> ZenohTLS:
    """A certificate ``cn`` from the fleet's CA that expired yesterday (make_certs.py's own ``make_leaf``)."""
    import importlib.util

    from cryptography import x509
    from cryptography.hazmat.primitives import serialization

    spec = importlib.util.spec_from_file_location("make_certs", MAKE_CERTS)
    make_certs = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(make_certs)
    ca = (x509.load_pem_x509_certificate((pki.fleet / "ca.pem").read_bytes()),
          serialization.load_pem_private_key((pki.fleet / "ca-key.pem").read_bytes(), None))
    out.mkdir(parents=True, exist_ok=True)
    make_certs._write(out, cn, *make_certs.make_leaf(ca, cn, days=1, valid_from_days=-2), True)
    return ZenohTLS(str(pki.fleet / "ca.pem"), str(out / f"{cn}.pem"), str(out / f"{cn}-key.pem"))


def start_router(endpoint: str, pki: FleetPKI | None, config: Path | None = None) -> subprocess.Popen:
    """The router of the shipped config (or ``config``) on ``endpoint`` (tls/ with ``pki``'s certificates; without:
    plain tcp, no access control, router.py --insecure-plain)."""
    extra = ["--certs", str(pki.fleet)] if pki is not None else ["--insecure-plain"]
    if config is not None:
        extra += ["--config", str(config)]
    p = subprocess.Popen([sys.executable, str(ROUTER), "--listen", endpoint, *extra], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    assert "up" in line, f"router did not start: {line!r} {p.stderr.read() if p.poll() is not None else ''}"
    return p


def kill(p: subprocess.Popen) -> None:
    p.kill()  # SIGKILL: no goodbye to anyone
    p.wait()
