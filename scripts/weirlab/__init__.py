"""What the scripts share (scripts/, foam_cases/, the tests): `files`, the one atomic write;
`readers`, the readers of what runs and campaigns write and of resolved scenes; `cli`, the
argument parser every tool uses; `foam`, the steps of scripts/foam_run that are Python.

Importable without installation: scripts/ is on sys.path for every script in it, and
foam_cases/ and tests/ put it there (`sys.path.insert(0, ROOT/scripts)`).
"""
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MPS = os.path.join(ROOT, "build", "bin", "mps")
