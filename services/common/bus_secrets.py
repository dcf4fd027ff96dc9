"""Deploy-time secrets of the bus: a CA, the router's TLS certificate, a password per principal.

`python -m services.common.bus_secrets --out DIR [--host NAME ...] [--namespace NS]`

They are made where the deployment runs and never committed (`.secrets/` is ignored).
The layout gives every principal one folder holding only what it needs, so compose can
mount each service's folder alone, read-only:

  DIR/ca/{ca.pem,key.pem}                     the CA's key: mounted nowhere, kept to reissue
  DIR/router/{cert.pem,key.pem,ca.pem,users.txt,user,password}
  DIR/<principal>/{ca.pem,user,password}      one per principal of proto.keys.PRINCIPALS
  DIR/gateway/api-keys                        the REST API's keys (`admin:KEY` at first)
  DIR/{gateway,viewer}/view-secret            signs and checks links to a run's 3D view

`users.txt` holds the `user:password` lines of the router's
`transport/auth/usrpwd/dictionary_file`. The router's own `user`/`password` let its
health check log in; the access control grants that login nothing.

Idempotent: what exists is kept (the CA, every password), so re-running after adding a
`--host` only reissues the router's certificate, and running it on every `make` or test
setup changes nothing. Files are 0600 and folders 0700.
"""

from __future__ import annotations

import argparse
import datetime
import ipaddress
import os
import secrets
from collections.abc import Iterable, Sequence
from pathlib import Path

from cryptography import x509
from cryptography.exceptions import InvalidSignature
from cryptography.hazmat.primitives import hashes, serialization
from cryptography.hazmat.primitives.asymmetric import ec
from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID

from proto.keys import PRINCIPALS, VIEWER
from services.common.view_tokens import VIEW_SECRET_FILE, ensure_secret_file

# The router logs in too (its container health check); it is not a principal of the
# registry because the access control grants it nothing.
ROUTER = "router"
CA_DIR = "ca"
DEFAULT_HOSTS = ("router", "localhost", "127.0.0.1")
_VALID = datetime.timedelta(days=3650)


def principals() -> tuple[str, ...]:
    """Every login the router knows: the registry's principals and the router itself."""
    return (*PRINCIPALS, ROUTER) if ROUTER not in PRINCIPALS else PRINCIPALS


def _write(path: Path, data: bytes) -> None:
    """Write a secret file 0600 from its creation on (never world-readable, even briefly)."""
    tmp = path.with_name(f".{path.name}.tmp")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "wb") as f:
        f.write(data)
    os.chmod(tmp, 0o600)
    os.replace(tmp, path)


def _folder(path: Path) -> Path:
    path.mkdir(parents=True, exist_ok=True)
    os.chmod(path, 0o700)
    return path


def _pem_key(key: ec.EllipticCurvePrivateKey) -> bytes:
    return key.private_bytes(
        serialization.Encoding.PEM,
        serialization.PrivateFormat.PKCS8,
        serialization.NoEncryption(),
    )


def _name(common_name: str) -> x509.Name:
    return x509.Name(
        [
            x509.NameAttribute(NameOID.ORGANIZATION_NAME, "rhtamp"),
            x509.NameAttribute(NameOID.COMMON_NAME, common_name),
        ]
    )


def _ensure_ca(out: Path, namespace: str) -> tuple[x509.Certificate, ec.EllipticCurvePrivateKey]:
    folder = _folder(out / CA_DIR)
    cert_path, key_path = folder / "ca.pem", folder / "key.pem"
    if cert_path.exists() and key_path.exists():
        cert = x509.load_pem_x509_certificate(cert_path.read_bytes())
        key = serialization.load_pem_private_key(key_path.read_bytes(), password=None)
        if not isinstance(key, ec.EllipticCurvePrivateKey):
            raise ValueError(f"{key_path}: not an EC key; remove {folder} to start over")
        return cert, key
    key = ec.generate_private_key(ec.SECP256R1())
    now = datetime.datetime.now(datetime.UTC)
    name = _name(f"rhtamp bus CA ({namespace})")
    cert = (
        x509.CertificateBuilder()
        .subject_name(name)
        .issuer_name(name)
        .public_key(key.public_key())
        .serial_number(x509.random_serial_number())
        .not_valid_before(now - datetime.timedelta(minutes=5))
        .not_valid_after(now + _VALID)
        .add_extension(x509.BasicConstraints(ca=True, path_length=0), critical=True)
        .add_extension(
            x509.KeyUsage(
                digital_signature=False,
                content_commitment=False,
                key_encipherment=False,
                data_encipherment=False,
                key_agreement=False,
                key_cert_sign=True,
                crl_sign=True,
                encipher_only=False,
                decipher_only=False,
            ),
            critical=True,
        )
        .add_extension(x509.SubjectKeyIdentifier.from_public_key(key.public_key()), critical=False)
        .sign(key, hashes.SHA256())
    )
    _write(key_path, _pem_key(key))
    _write(cert_path, cert.public_bytes(serialization.Encoding.PEM))
    return cert, key


def _san(hosts: Iterable[str]) -> list[x509.GeneralName]:
    names: list[x509.GeneralName] = []
    for h in dict.fromkeys(hosts):  # ordered, no duplicates
        try:
            names.append(x509.IPAddress(ipaddress.ip_address(h)))
        except ValueError:
            names.append(x509.DNSName(h))
    return names


def _covers(cert: x509.Certificate, ca: x509.Certificate, wanted: list[x509.GeneralName]) -> bool:
    """Whether an existing router certificate is still good: issued by this CA, not
    about to expire, and naming every host asked for."""
    try:
        cert.verify_directly_issued_by(ca)
    except (ValueError, TypeError, InvalidSignature):
        return False
    soon = datetime.datetime.now(datetime.UTC) + datetime.timedelta(days=30)
    if cert.not_valid_after_utc < soon:
        return False
    try:
        have = set(cert.extensions.get_extension_for_class(x509.SubjectAlternativeName).value)
    except x509.ExtensionNotFound:
        return False
    return set(wanted) <= have


def _ensure_router_cert(
    folder: Path, ca: x509.Certificate, ca_key: ec.EllipticCurvePrivateKey, hosts: Sequence[str]
) -> None:
    cert_path, key_path = folder / "cert.pem", folder / "key.pem"
    wanted = _san([*DEFAULT_HOSTS, *hosts])
    if cert_path.exists() and key_path.exists():
        existing = x509.load_pem_x509_certificate(cert_path.read_bytes())
        if _covers(existing, ca, wanted):
            return
    key = ec.generate_private_key(ec.SECP256R1())
    now = datetime.datetime.now(datetime.UTC)
    cert = (
        x509.CertificateBuilder()
        .subject_name(_name(ROUTER))
        .issuer_name(ca.subject)
        .public_key(key.public_key())
        .serial_number(x509.random_serial_number())
        .not_valid_before(now - datetime.timedelta(minutes=5))
        .not_valid_after(now + _VALID)
        .add_extension(x509.BasicConstraints(ca=False, path_length=None), critical=True)
        .add_extension(x509.SubjectAlternativeName(wanted), critical=False)
        .add_extension(x509.ExtendedKeyUsage([ExtendedKeyUsageOID.SERVER_AUTH]), critical=False)
        .add_extension(
            x509.AuthorityKeyIdentifier.from_issuer_public_key(ca_key.public_key()), critical=False
        )
        .sign(ca_key, hashes.SHA256())
    )
    _write(key_path, _pem_key(key))
    _write(cert_path, cert.public_bytes(serialization.Encoding.PEM))


def _ensure_login(folder: Path, user: str, ca_pem: bytes) -> str:
    """The principal's folder: the CA to trust, its user name, its password (kept)."""
    if not (folder / "ca.pem").exists() or (folder / "ca.pem").read_bytes() != ca_pem:
        _write(folder / "ca.pem", ca_pem)
    if not (folder / "user").exists() or (folder / "user").read_text().strip() != user:
        _write(folder / "user", user.encode())
    pw_path = folder / "password"
    password = pw_path.read_text().strip() if pw_path.exists() else ""
    if not password:
        # URL-safe base64: never a ':' (the dictionary's separator) nor a newline.
        password = secrets.token_urlsafe(32)
        _write(pw_path, password.encode())
    return password


API_KEYS_FILE = "api-keys"


def ensure_api_keys_file(path: str | Path) -> Path:
    """A gateway's `RHTAMP_API_KEYS_FILE`: an `admin` key to start with; add a
    `name:key` line per user (kept as it is on later runs)."""
    p = Path(path)
    if not p.exists():
        _folder(p.parent)
        _write(p, f"admin:{secrets.token_urlsafe(32)}\n".encode())
    return p


def _ensure_api_keys(folder: Path) -> None:
    ensure_api_keys_file(folder / API_KEYS_FILE)


def ensure_secrets(out: str | Path, hosts: Sequence[str] = (), namespace: str = "rhtamp") -> Path:
    """Create what is missing under `out` (see the module docstring); returns `out`."""
    root = _folder(Path(out))
    ca, ca_key = _ensure_ca(root, namespace)
    ca_pem = ca.public_bytes(serialization.Encoding.PEM)
    lines = []
    for user in principals():
        password = _ensure_login(_folder(root / user), user, ca_pem)
        lines.append(f"{user}:{password}\n")
    router = root / ROUTER
    _ensure_router_cert(router, ca, ca_key, hosts)
    _ensure_api_keys(root / "gateway")
    # The gateway signs view links and the viewer checks them: one secret, two copies.
    view = ensure_secret_file(root / "gateway" / VIEW_SECRET_FILE)
    ensure_secret_file(root / VIEWER / VIEW_SECRET_FILE, view)
    users = "".join(lines).encode()
    users_path = router / "users.txt"
    if not users_path.exists() or users_path.read_bytes() != users:
        _write(users_path, users)
    return root


def main(argv: Sequence[str] | None = None) -> None:
    ap = argparse.ArgumentParser(
        prog="python -m services.common.bus_secrets",
        description="create the bus's CA, router certificate and passwords (keeps what exists)",
    )
    ap.add_argument("--out", required=True, help="the secrets folder, e.g. .secrets")
    ap.add_argument(
        "--host",
        action="append",
        default=[],
        help="another name or address clients dial the router by (repeatable)",
    )
    ap.add_argument("--namespace", default="rhtamp", help="the deployment's namespace (CA name)")
    args = ap.parse_args(argv)
    root = ensure_secrets(args.out, args.host, args.namespace)
    print(f"bus secrets in {root}: {', '.join(principals())}")


if __name__ == "__main__":
    main()
