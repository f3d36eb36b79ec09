"""Saving a matplotlib figure so that its final name always holds a whole PNG: the image is
written to a temporary name beside it (".NAME.PID.tmp", the name linefocus's own writers use, so
a run folder holding a leftover one is still recognised as a run folder) and renamed over the
final name. A crash or a full disk leaves the previous file or none, never a truncated one."""
import os


def save_figure(fig, path, dpi, metadata=None):
    """metadata: PNG text chunks, e.g. {"Title": ...} (matplotlib's savefig metadata)."""
    folder, name = os.path.split(path)
    tmp = os.path.join(folder, ".%s.%d.tmp" % (name, os.getpid()))
    try:
        fig.savefig(tmp, dpi=dpi, format="png", metadata=metadata)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
