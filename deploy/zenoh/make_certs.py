"""Make a lab fleet's Zenoh certificates: one CA, the router's server certificate, one client certificate per name.

    .venv/bin/python deploy/zenoh/make_certs.py OUT --router zenoh-router --router 127.0.0.1 \\
        --instances m2occ-serve --monitors m2occ-monitor [--ros2-readers ros2-tools] [--no-role guest] \\
        [--ca-name "fleet-eu CA"] [--days 365]

Writes OUT/ca.pem (+ ca-key.pem: keep it off the fleet), OUT/router.pem + router-key.pem (server and client
authentication, valid for every --router name or IP address), and OUT/<name>.pem + <name>-key.pem per client name:
the certificate's common name is the name, which is what the router's access control matches
(``m2occ zenoh-acl``). Keys are ECDSA P-256, unencrypted PEM (PKCS#8), written owner-only. Existing files are
refused unless --force. For a production fleet use the organisation's own CA; this is for labs and tests.

After it, write the router's access control for these names:

    .venv/bin/m2occ zenoh-acl --instances m2occ-serve --monitors m2occ-monitor --write deploy/zenoh/router.json5
"""

from __future__ import annotations

import argparse
import datetime
import ipaddress
import os
import sys
from pathlib import Path


def _name(cn: str):
    from cryptography import x509
    from cryptography.x509.oid import NameOID

    return x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, cn)])


def _write(folder: Path, stem: str, cert, key, force: bool) -> None:
    from cryptography.hazmat.primitives import serialization

    pem, key_pem = folder / f"{stem}.pem", folder / f"{stem}-key.pem"
    for p in (pem, key_pem):
        if p.exists() and not force:
            raise FileExistsError(f"{p} exists (give --force to replace it)")
    pem.write_bytes(cert.public_bytes(serialization.Encoding.PEM))
    fd = os.open(key_pem, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "wb") as f:
        f.write(key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                  serialization.NoEncryption()))


def make_ca(cn: str, days: int = 365):
    """A self-signed CA certificate and its key."""
    from cryptography import x509
    from cryptography.hazmat.primitives import hashes
    from cryptography.hazmat.primitives.asymmetric import ec

    now = datetime.datetime.now(datetime.UTC)
    key = ec.generate_private_key(ec.SECP256R1())
    cert = (x509.CertificateBuilder().subject_name(_name(cn)).issuer_name(_name(cn)).public_key(key.public_key())
            .serial_number(x509.random_serial_number()).not_valid_before(now - datetime.timedelta(hours=1))
            .not_valid_after(now + datetime.timedelta(days=days))
            .add_extension(x509.BasicConstraints(ca=True, path_length=0), critical=True)
            .add_extension(x509.KeyUsage(digital_signature=True, key_cert_sign=True, crl_sign=True,
                                         content_commitment=False, key_encipherment=False, data_encipherment=False,
                                         key_agreement=False, encipher_only=False, decipher_only=False), critical=True)
            .add_extension(x509.SubjectKeyIdentifier.from_public_key(key.public_key()), critical=False)
            .sign(key, hashes.SHA256()))
    return cert, key


def make_leaf(ca, cn: str, hosts: list[str] = (), days: int = 365, valid_from_days: float = -1 / 24):
    """A certificate for ``cn`` signed by ``ca`` (cert, key): client and server authentication, with ``hosts``
    (DNS names or IP addresses) as its subject alternative names, valid from ``valid_from_days`` for ``days``."""
    from cryptography import x509
    from cryptography.hazmat.primitives import hashes
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import ExtendedKeyUsageOID

    ca_cert, ca_key = ca
    now = datetime.datetime.now(datetime.UTC)
    key = ec.generate_private_key(ec.SECP256R1())
    alt: list[x509.GeneralName] = []
    for h in hosts:
        try:
            alt.append(x509.IPAddress(ipaddress.ip_address(h)))
        except ValueError:
            alt.append(x509.DNSName(h))
    start = now + datetime.timedelta(days=valid_from_days)
    b = (x509.CertificateBuilder().subject_name(_name(cn)).issuer_name(ca_cert.subject).public_key(key.public_key())
         .serial_number(x509.random_serial_number()).not_valid_before(start)
         .not_valid_after(start + datetime.timedelta(days=days))
         .add_extension(x509.BasicConstraints(ca=False, path_length=None), critical=True)
         .add_extension(x509.ExtendedKeyUsage([ExtendedKeyUsageOID.SERVER_AUTH, ExtendedKeyUsageOID.CLIENT_AUTH]),
                        critical=False)
         .add_extension(x509.AuthorityKeyIdentifier.from_issuer_public_key(ca_key.public_key()), critical=False))
    if alt:
        b = b.add_extension(x509.SubjectAlternativeName(alt), critical=False)
    return b.sign(ca_key, hashes.SHA256()), key


def make_fleet(out: Path, routers: list[str], clients: list[str], days: int = 365, force: bool = False,
               ca_name: str = "m2occ fleet CA") -> dict[str, Path]:
    """Write the CA, the router's certificate and one per client name into ``out``; {stem: certificate path}."""
    out.mkdir(parents=True, exist_ok=True)
    ca = make_ca(ca_name, days)
    _write(out, "ca", *ca, force)
    written = {"ca": out / "ca.pem"}
    _write(out, "router", *make_leaf(ca, routers[0] if routers else "zenoh-router", routers, days), force)
    written["router"] = out / "router.pem"
    for cn in clients:
        _write(out, cn, *make_leaf(ca, cn, [], days), force)
        written[cn] = out / f"{cn}.pem"
    return written


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", type=Path, help="folder for the PEM files (created)")
    ap.add_argument("--router", action="append", default=[], help="the router's DNS name or IP address (repeat)")
    for role in ("instances", "monitors", "ros2-readers"):
        ap.add_argument(f"--{role}", nargs="+", default=[], metavar="CN", help=f"common names of the {role}")
    ap.add_argument("--no-role", nargs="+", default=[], metavar="CN",
                    help="common names of certificates the fleet's CA issues without a role (left out of the hint)")
    ap.add_argument("--ca-name", default="m2occ fleet CA",
                    help="the CA's common name (default 'm2occ fleet CA'); give each fleet's CA its own, so that a "
                    "certificate of another fleet is told apart by name in every error")
    ap.add_argument("--days", type=int, default=365, help="validity (default 365)")
    ap.add_argument("--force", action="store_true", help="replace existing files")
    args = ap.parse_args(argv)
    names = [*args.instances, *args.monitors, *args.ros2_readers, *args.no_role]
    bad = [n for n in names if not n or "/" in n or n.startswith(".") or n in ("ca", "router")]
    if bad or len(set(names)) != len(names):
        print(f"make_certs: --instances/--monitors/--ros2-readers/--no-role: names must be unique file stems, got "
              f"{names}", file=sys.stderr)
        return 2
    if not args.router:
        print("make_certs: --router: give the router's DNS name or IP address", file=sys.stderr)
        return 2
    try:
        written = make_fleet(args.out, args.router, names, args.days, args.force, args.ca_name)
    except FileExistsError as exc:
        print(f"make_certs: {exc}", file=sys.stderr)
        return 2
    print("\n".join(f"wrote {p}" for p in written.values()))
    flags = " ".join(f"--{r} {' '.join(getattr(args, r.replace('-', '_')))}"
                     for r in ("instances", "monitors", "ros2-readers") if getattr(args, r.replace("-", "_")))
    if flags:  # only the roles asked for: a --no-role certificate gets none
        print(f"next: m2occ zenoh-acl {flags} --write deploy/zenoh/router.json5")
    return 0


if __name__ == "__main__":
    sys.exit(main())
