"""The `capkit` command of a pip-installed capkit: runs the command line built with the module
(capkit/bin/capkit) with the same arguments."""
import os
import sys
from pathlib import Path


def main():
    tool = Path(__file__).resolve().parent / "bin" / "capkit"
    if not tool.is_file():
        sys.exit("capkit: the command line is not installed with this module (expected {})".format(tool))
    os.execv(str(tool), [str(tool)] + sys.argv[1:])
