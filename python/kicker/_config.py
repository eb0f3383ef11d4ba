"""Where the configs are, and config overrides from Python.

An env is built from a JSON config file (configs/rod_env.json,
configs/mdp_env.json); keyword overrides change any of its keys before the
C++ loader reads it, which validates every key exactly as for the command
line: a wrong value or an unknown key raises kicker.ConfigError naming the
key. Overrides nest like the file (``serve={"mode": "pass_to_attacker"}``)
or use dotted keys (``**{"serve.mode": "pass_to_attacker"}``); a key whose
value in the file names another config file (``sim``: "sim.json") takes a
dict of overrides for that file (``sim={"camera": {"noise": 0.0}}``).
"""

import contextlib
import json
import os
import tempfile
from pathlib import Path

from . import _data_dir


def data_dir():
    """The directory holding configs/ and assets/: $KICKER_DATA_DIR, else the
    one this package was built or installed with."""
    return Path(os.environ.get("KICKER_DATA_DIR") or _data_dir.DATA_DIR)


def configs_dir():
    return data_dir() / "configs"


def config_file(config, default_name):
    """The config file to load: `default_name` in configs/ when config is None;
    a relative path that does not exist as given is taken in data_dir()
    (as the C++ side's data_path does)."""
    if config is None:
        return configs_dir() / default_name
    p = Path(config)
    if p.is_absolute() or p.exists():
        return p.resolve()
    return data_dir() / p


def nest(overrides):
    """{"a.b": 1, "c": {"d": 2}} → {"a": {"b": 1}, "c": {"d": 2}}"""
    out = {}
    for key, value in overrides.items():
        if not isinstance(key, str) or not key:
            raise ValueError(f"config override key {key!r} is not a non-empty string")
        parts = key.split(".")
        node = out
        for p in parts[:-1]:
            node = node.setdefault(p, {})
            if not isinstance(node, dict):
                raise ValueError(f"config override '{key}': '{p}' is given both as a value and as a section")
        if isinstance(value, dict):
            value = nest(value)
            if isinstance(node.get(parts[-1]), dict):
                node[parts[-1]].update(value)
                continue
        node[parts[-1]] = value
    return out


class _Writer:
    """Writes the overridden files into a temporary directory, remembering
    which written file stands for which original (for error messages)."""

    def __init__(self, directory):
        self.directory = Path(directory)
        self.originals = {}

    def write(self, src, patch, key_prefix=""):
        src = Path(src)
        try:
            with open(src) as f:
                doc = json.load(f)
        except OSError as e:
            raise FileNotFoundError(f"{src}: cannot open config file ({e.strerror})") from None
        merged = self._merge(doc, patch, src.parent, key_prefix)
        out = self.directory / (src.name if not self.originals else f"{len(self.originals)}_{src.name}")
        with open(out, "w") as f:
            json.dump(merged, f, indent=1)
        self.originals[str(out)] = str(src)
        return out

    def _merge(self, doc, patch, base, key_prefix):
        # paths in the file are relative to its directory: make them absolute
        out = self._absolute(doc, base)
        for key, value in patch.items():
            full = f"{key_prefix}{key}"
            old = doc.get(key) if isinstance(doc, dict) else None
            if isinstance(value, dict) and isinstance(old, str) and old.endswith(".json") and (base / old).is_file():
                out[key] = str(self.write(base / old, value, full + "."))
            elif isinstance(value, dict) and isinstance(old, dict):
                out[key] = self._merge(old, value, base, full + ".")
            else:
                out[key] = value
        return out

    @staticmethod
    def _absolute(v, base):
        if isinstance(v, str) and v and len(v) < 256:
            try:
                if (base / v).exists():
                    return str((base / v).resolve())
            except OSError:
                pass
        if isinstance(v, dict):
            # keys starting with '_' are comments
            return {k: x if k.startswith("_") else _Writer._absolute(x, base) for k, x in v.items()}
        return v

    def explain(self, message):
        for written, original in self.originals.items():
            message = message.replace(written, f"{original} (with overrides)")
        return message


@contextlib.contextmanager
def overridden(path, overrides):
    """Yields the path of `path` with `overrides` applied (the file itself
    when there are none); errors raised inside name the original file."""
    if not overrides:
        yield str(path)
        return
    with tempfile.TemporaryDirectory(prefix="kicker-config-") as tmp:
        writer = _Writer(tmp)
        out = writer.write(path, nest(overrides))
        try:
            yield str(out)
        except Exception as e:
            message = writer.explain(str(e))
            if message == str(e):
                raise
            try:
                error = type(e)(message)
            except Exception:
                raise e from None
            raise error from None
