"""`overfomo watch`: the live view of a flight log folder, while the flight writes it or afterwards."""

from __future__ import annotations

import argparse
from pathlib import Path

DESCRIPTION = """\
Serve a web page that shows a flight from its log folder: the field outline and the planned path, the
flown track coloured by the commanded speed, the newest frame and the law's inputs for it, plots of cr, cl,
G, the commanded and the measured speed, a growing mosaic preview, and the flight's events. The page
follows the folder as `overfomo fly` writes it (updates are pushed, no reload) and replays a finished flight.

  overfomo watch runs/flight-20261216-101500              then open http://127.0.0.1:8080/
  overfomo fly ... --live-view 127.0.0.1:8080             the same page, served by the flight itself
"""


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "watch",
        help="a live web view of a flight log, during the flight or after",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("log", type=Path, metavar="LOG_DIR", help="a flight log folder (`overfomo fly --log`)")
    p.add_argument(
        "--listen",
        default="127.0.0.1:8080",
        metavar="HOST:PORT",
        help="where to serve the page (default 127.0.0.1:8080: this computer only; 0.0.0.0:PORT "
        "serves every interface)",
    )
    p.add_argument(
        "--token", metavar="TOKEN", help="a token the page must present: open http://HOST:PORT/?token=TOKEN"
    )
    p.set_defaults(handler=run)


def run(args) -> int:
    import asyncio

    from companion.live.view import check_flight_log_folder, parse_listen, serve_flight_log

    config = parse_listen(args.listen, token=args.token)
    folder = check_flight_log_folder(args.log)
    suffix = f"?token={args.token}" if args.token else ""
    try:
        asyncio.run(
            serve_flight_log(
                folder,
                config,
                started=lambda url: print(
                    f"live view of {folder} on {url}{suffix} (Ctrl-C to stop)", flush=True
                ),
            )
        )
    except KeyboardInterrupt:
        print("stopped")
    return 0
