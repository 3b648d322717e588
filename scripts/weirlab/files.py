"""The one atomic write: the file appears whole or not at all.

The text goes to a temporary file in the target's directory (so the rename stays on one file
system), is flushed and fsync'ed, and os.replace puts it in place. An exception (or Ctrl-C)
while writing removes the temporary file and leaves the old file as it was; a process killed
outright (SIGKILL) also leaves the old file as it was, and a `NAME.*.tmp` beside it that nothing
reads. The temporary name is unique to the process and thread, so that two writers of one file
(tasks of a SLURM array writing a campaign's plan.json) never write into each other's.
"""
import contextlib
import json
import os
import threading


@contextlib.contextmanager
def atomic_open(path, mode="w"):
    """A file object for `path` ("w" or "wb") that replaces `path` when the block ends without
    an exception."""
    tmp = "%s.%d.%d.tmp" % (path, os.getpid(), threading.get_ident())
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)  # the umask applies, as to open()
    try:
        with os.fdopen(fd, mode) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def write_text(path, text):
    with atomic_open(path) as f:
        f.write(text)


def write_json(path, value, indent=2, newline=False):
    """json.dump(value, indent=indent), and a final newline when asked."""
    with atomic_open(path) as f:
        json.dump(value, f, indent=indent)
        if newline:
            f.write("\n")


def save_figure(fig, path, **savefig_options):
    """A matplotlib figure as PNG."""
    with atomic_open(path, "wb") as f:
        fig.savefig(f, format="png", **savefig_options)
