"""What every plotting script does first, before it imports anything that may be missing:
`--help` (or `-h`) prints the script's description and exits 0, and a module the script needs
that this Python cannot import ends it with one line naming the module and the Debian package
that has it, instead of a traceback. A `python3` from pyenv, conda or a venv often lacks them
where Debian's /usr/bin/python3 has them; `linefocus --plots` picks the one that has them."""
import os
import sys

DEBIAN_PACKAGES = {"matplotlib": "python3-matplotlib", "numpy": "python3-numpy"}


def start(doc, modules=("matplotlib", "numpy"), argv=None):
    argv = sys.argv if argv is None else argv
    if any(a in ("-h", "--help") for a in argv[1:]):
        try:
            print(doc.strip())
            sys.stdout.flush()
        except BrokenPipeError:  # a pager or `head` stopped reading: nothing more to say
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        sys.exit(0)
    name = os.path.basename(argv[0])
    for module in modules:
        try:
            __import__(module)
        except ImportError:
            package = DEBIAN_PACKAGES.get(module, "python3-" + module)
            print("%s: %s has no module %s (Debian: sudo apt-get install %s; or run the script "
                  "with a Python that has it, e.g. /usr/bin/python3)" %
                  (name, sys.executable, module, package), file=sys.stderr)
            sys.exit(1)
