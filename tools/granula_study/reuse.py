# SPDX-License-Identifier: MIT
"""Whether a variant's earlier run can be reused.

When a run ends (whatever its status, unless it was interrupted) the study
writes study_run.json into its folder: the run's exit code, wall time and a
fingerprint of everything that decided its result:

  config_sha256   the bytes of the variant's config.json as written
  bases           sha256 of every file of the base chain (the study's base
                  and the bases it names in turn), by absolute path
  granula         sha256 of the granula executable and its --version line
  plugins         sha256 of each plugin library the run loaded (the pipeline
                  of its resolved_config.json), by id
  threads         --threads of the run (wall times and, in the last digits,
                  results depend on it)

A later invocation reuses the run when study_run.json exists and the same
fingerprint computed now is equal; otherwise, or with --rerun, the folder is
emptied and the variant runs again. A folder without study_run.json is a run
that was interrupted (or never started) and runs again.
"""
import hashlib
import json
import os

STAMP = "study_run.json"


class Hashes:
    """sha256 of files, cached by (path, size, mtime) within one invocation."""

    def __init__(self):
        self._cache = {}

    def of(self, path):
        try:
            st = os.stat(path)
        except OSError:
            return None
        key = (path, st.st_size, st.st_mtime_ns)
        if key not in self._cache:
            h = hashlib.sha256()
            with open(path, "rb") as f:
                for block in iter(lambda: f.read(1 << 20), b""):
                    h.update(block)
            self._cache[key] = h.hexdigest()
        return self._cache[key]


def text_sha256(text):
    return hashlib.sha256(text.encode()).hexdigest()


def base_chain(base_path):
    """The base config and the bases it names (their "base" keys), absolute."""
    chain, path = [], os.path.abspath(base_path)
    while path and path not in chain and len(chain) < 16:
        chain.append(path)
        try:
            with open(path) as f:
                doc = json.load(f)
        except (OSError, ValueError):
            break
        nxt = doc.get("base") if isinstance(doc, dict) else None
        path = os.path.normpath(os.path.join(os.path.dirname(path), nxt)) if isinstance(nxt, str) else None
    return chain


def run_plugins(run_dir):
    """Ids of the plugins a run's pipeline loaded, from its resolved_config.json."""
    try:
        with open(os.path.join(run_dir, "resolved_config.json")) as f:
            pipeline = json.load(f).get("pipeline", [])
    except (OSError, ValueError, AttributeError):
        return []
    return sorted({e.get("plugin") for e in pipeline if isinstance(e, dict) and isinstance(e.get("plugin"), str)})


class Fingerprints:
    def __init__(self, granula, version, plugin_files, base_path):
        self.hashes = Hashes()
        self.granula = {"sha256": self.hashes.of(granula), "version": version}
        self.plugin_files = plugin_files  # id -> library file
        self.bases = {p: self.hashes.of(p) for p in base_chain(base_path)}

    def plugins(self, ids):
        return {i: self.hashes.of(self.plugin_files[i]) if i in self.plugin_files else None for i in ids}

    def of(self, config_text, threads, plugin_ids):
        return {"config_sha256": text_sha256(config_text), "bases": self.bases, "granula": self.granula,
                "plugins": self.plugins(plugin_ids), "threads": threads}


def read_stamp(run_dir):
    try:
        with open(os.path.join(run_dir, STAMP)) as f:
            stamp = json.load(f)
        return stamp if isinstance(stamp, dict) and "fingerprint" in stamp else None
    except (OSError, ValueError):
        return None


def reusable(run_dir, config_text, threads, fingerprints):
    """The stamp of a run that can be reused, else None (and why not)."""
    stamp = read_stamp(run_dir)
    if stamp is None:
        return None, "no earlier result" if not os.path.isdir(run_dir) else "the earlier run did not finish"
    old = stamp["fingerprint"]
    now = fingerprints.of(config_text, threads, sorted((old.get("plugins") or {}).keys()))
    for key, why in (("config_sha256", "its config changed"), ("bases", "the base config changed"),
                     ("granula", "granula changed"), ("plugins", "a plugin library changed"),
                     ("threads", "the thread count changed")):
        if old.get(key) != now[key]:
            return None, why
    return stamp, ""


def write_stamp(run_dir, stamp):
    tmp = os.path.join(run_dir, STAMP + ".tmp")
    with open(tmp, "w") as f:
        json.dump(stamp, f, indent=2)
        f.write("\n")
    os.replace(tmp, os.path.join(run_dir, STAMP))
