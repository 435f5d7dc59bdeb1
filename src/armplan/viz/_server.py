"""meshcat's server (``meshcat.servers.zmqserver``) as armplan runs it: its web page served on
127.0.0.1 only (meshcat's own listens on every interface, 0.0.0.0), and the server ended by
the kernel when the process that started it ends, however it ends (Linux's
``PR_SET_PDEATHSIG``: closing the terminal used to leave it running, re-parented to init).

Run as ``python -m armplan.viz._server PARENT_PID``; prints meshcat's ``zmq_url=`` and
``web_url=`` lines.
"""

from __future__ import annotations

import os
import sys
from typing import Any

from .._signals import die_with_parent


def main() -> None:
    die_with_parent(int(sys.argv[1]) if len(sys.argv) > 1 else os.getppid())
    import tornado.web

    listen = tornado.web.Application.listen

    def local(
        self: tornado.web.Application, port: int, address: str = "127.0.0.1", **kw: Any
    ) -> Any:
        return listen(self, port, address=address, **kw)

    tornado.web.Application.listen = local  # type: ignore[method-assign, assignment]
    import warnings

    with warnings.catch_warnings():  # meshcat 0.3.2 imports pyzmq's deprecated ioloop
        warnings.simplefilter("ignore", DeprecationWarning)
        from meshcat.servers import zmqserver

    sys.argv = sys.argv[:1]  # meshcat's own options: none
    zmqserver.main()


if __name__ == "__main__":
    main()
