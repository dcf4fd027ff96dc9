"""A TCP proxy for tests that cuts the first event stream through it mid-way, as a
dropped Wi-Fi link or a restarted load balancer would."""

from __future__ import annotations

import contextlib
import socket
import threading
from types import TracebackType


class CuttingProxy:
    """Forwards 127.0.0.1:<port> to `upstream`; the first connection whose request asks
    for `/events` is closed after `cut_after` bytes of its response."""

    def __init__(self, upstream: tuple[str, int], cut_after: int = 3000) -> None:
        self.upstream, self.cut_after = upstream, cut_after
        self.streams = 0  # event streams opened through the proxy
        self.cuts = 0
        self._server = socket.create_server(("127.0.0.1", 0))
        self.port = int(self._server.getsockname()[1])
        self._closed = False
        self._lock = threading.Lock()
        threading.Thread(target=self._accept, daemon=True).start()

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def __enter__(self) -> CuttingProxy:
        return self

    def __exit__(
        self, t: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None
    ) -> None:
        self._closed = True
        self._server.close()

    def _accept(self) -> None:
        while not self._closed:
            try:
                client, _ = self._server.accept()
            except OSError:
                return
            threading.Thread(target=self._serve, args=(client,), daemon=True).start()

    def _serve(self, client: socket.socket) -> None:
        # A kept-alive connection carries several requests: each one read is looked at,
        # and the response bytes after the stream's request counted towards the cut.
        up = socket.create_connection(self.upstream)
        armed = threading.Event()
        threading.Thread(target=self._requests, args=(client, up, armed), daemon=True).start()
        sent = 0
        try:
            while True:
                chunk = up.recv(4096)
                if not chunk:
                    break
                if armed.is_set() and sent + len(chunk) >= self.cut_after:
                    client.sendall(chunk[: self.cut_after - sent])
                    break
                client.sendall(chunk)
                if armed.is_set():
                    sent += len(chunk)
        except OSError:
            pass
        finally:
            for s in (client, up):
                with contextlib.suppress(OSError):
                    s.shutdown(socket.SHUT_RDWR)
                s.close()

    def _requests(self, src: socket.socket, dst: socket.socket, armed: threading.Event) -> None:
        try:
            while chunk := src.recv(65536):
                if chunk.startswith(b"GET ") and b"/events" in chunk.split(b"\r\n", 1)[0]:
                    with self._lock:
                        self.streams += 1
                        if self.cuts == 0:
                            self.cuts = 1
                            armed.set()
                dst.sendall(chunk)
        except OSError:
            pass
