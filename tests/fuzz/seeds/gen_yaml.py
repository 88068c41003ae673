import os, re, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # corpus_lib beside this file
from corpus_lib import *

scen = os.path.join(ROOT, "pipelines", "scenarios")

def top_keys(text):
    return {m.group(1) for m in re.finditer(r"^([A-Za-z_]+):", text, re.M)}

def drop_top(text, keys):
    """The text without these top-level keys (each with its indented block)."""
    out, skipping = [], False
    for line in text.splitlines(keepends=True):
        m = re.match(r"^([A-Za-z_]+):", line)
        if m:
            skipping = m.group(1) in keys
        elif line.strip() and not line[0].isspace() and not line.startswith("#"):
            skipping = False
        if not skipping:
            out.append(line)
    return "".join(out)

for name in sorted(os.listdir(scen)):
    text = open(os.path.join(scen, name)).read()
    m = re.search(r"^extends:\s*(\S+)\s*$", text, re.M)
    if m:
        # Flatten: the base without the keys this file sets, then this file without `extends`.
        base = open(os.path.join(scen, m.group(1))).read()
        own = drop_top(text, {"extends"})
        text = drop_top(base, top_keys(own)).rstrip("\n") + "\n\n" + own
    put("scenario_yaml", name, text)

sweeps = os.path.join(ROOT, "pipelines", "sweeps")
for name in sorted(os.listdir(sweeps)):
    text = open(os.path.join(sweeps, name)).read()
    put("sweep", name, text)
    # The same sweep over base pipelines that exist wherever the fuzzer runs (its own executable),
    # so that parsing succeeds and the cells are expanded too.
    selfpath = re.sub(r"\{\s*name:\s*([\w.+-]+),\s*path:\s*[^}]+\}",
                      lambda m: "{name: %s, path: /proc/self/exe}" % m.group(1), text)
    selfpath = re.sub(r"(?m)^pipelines:\s*\[(.*)\]\s*$",
                      lambda m: "pipelines: [%s]" % ", ".join(
                          "{name: %s, path: /proc/self/exe}" % os.path.splitext(os.path.basename(p.strip()))[0]
                          for p in m.group(1).split(",")), selfpath)
    if selfpath != text and name in ("fig14.yaml", "fig16.yaml"):
        put("sweep", os.path.splitext(name)[0] + "_self_exe.yaml", selfpath)
