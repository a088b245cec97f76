#!/usr/bin/env python3
"""Exports every shipped checkpoint to its blob with the flags of models/manifest.json, the same
flags the tests (tests/models) use to prove the committed blobs are what the exporter makes.

    /usr/bin/python3 tools/train/export_models.py [--build build]   # after training

Replaces the committed blobs (they are regenerated from the committed checkpoints).
"""

import argparse
import json
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", type=Path, default=ROOT / "build")
    args = parser.parse_args()
    exporter = args.build / "tools" / "export" / "flipnet-export"
    for entry in json.loads((ROOT / "models" / "manifest.json").read_text()):
        folder = Path("models") / entry["task"]
        command = [str(exporter), str(folder / f"{entry['net']}.pt"), "-o",
                   str(folder / f"{entry['net']}.flip"), "--force"] + entry["export_args"]
        print("+", " ".join(command[1:]), flush=True)
        subprocess.run(command, cwd=ROOT, check=True)


if __name__ == "__main__":
    main()
