"""Load a module of a case folder by its path under openfoam_ref/ (the case folders hold modules
of the same name, e.g. extract.py and make_mesh.py, so they are not importable by name)."""
import importlib.util
import os

ROOT = os.path.dirname(os.path.abspath(__file__))


def load(relpath):
    """The module at openfoam_ref/<relpath>, e.g. load("heated_cylinder/extract.py")."""
    name = relpath.replace("/", "_").replace(".py", "")
    spec = importlib.util.spec_from_file_location(name, os.path.join(ROOT, relpath))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod
