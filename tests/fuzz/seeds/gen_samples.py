import json, os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # corpus_lib beside this file
from corpus_lib import *

def lines(run, name="samples.libsvm"):
    return open(os.path.join(WORK, "samples_" + run, name)).read().splitlines()

def dim_byte(d):
    assert 1 <= d <= 24
    return bytes([d - 1])

def sparse(line, limit=None):
    """The same row with the zeros left out (and the indices past `limit` cut): sparse LIBSVM."""
    w = line.split()
    keep = [t for t in w[1:] if float(t.split(":")[1]) != 0.0 and (limit is None or int(t.split(":")[0]) <= limit)]
    return " ".join([w[0]] + keep)

def interleave(rows, k):
    pos = [r for r in rows if r.startswith("+")]
    neg = [r for r in rows if r.startswith("-")]
    out = []
    for a, b in zip(pick(pos, k // 2), pick(neg, k - k // 2)):
        out += [a, b]
    return out

f14 = interleave(lines("f1-f4"), 30)
f10 = interleave(lines("f2_f5"), 30)
f71 = interleave(lines("paper"), 20)
put("samples", "dense_dim14.txt", dim_byte(14) + ("\n".join(f14) + "\n").encode())
put("samples", "dense_dim10.txt", dim_byte(10) + ("\n".join(f10) + "\n").encode())
put("samples", "sparse_dim14.txt", dim_byte(14) + ("\n".join(sparse(r) for r in f14[:20]) + "\n").encode())
put("samples", "sparse_dim24_of_71.txt", dim_byte(24) + ("\n".join(sparse(r, 24) for r in f71) + "\n").encode())
torn = "\n".join(f14[:10]) + "\n" + f14[10][: len(f14[10]) // 2]
put("samples", "torn_tail_dim14.txt", dim_byte(14) + torn.encode())
blank = "\n".join(f10[:6]) + "\n\n" + "\n".join(r.replace("+1 ", "1 ", 1) for r in f10[6:12]) + "\n"
put("samples", "blank_line_plain_1_dim10.txt", dim_byte(10) + blank.encode())
put("samples", "empty_dim7.txt", dim_byte(7))

for run in ("f1-f4", "paper"):
    put("samples_sidecar", "sidecar_%s.json" % run,
        open(os.path.join(WORK, "samples_" + run, "samples.libsvm.json")).read())
origins = lines("f1-f4", os.path.join("samples", "learner.origins.csv"))
put("samples_sidecar", "learner_origins.csv", "\n".join([origins[0]] + origins[1:31]) + "\n")
# The layout of earlier versions, without the evidence column; and a torn last line.
old = [",".join(c for i, c in enumerate(l.split(",")) if i != 5) for l in origins[:16]]
put("samples_sidecar", "origins_without_evidence.csv", "\n".join(old) + "\n")
put("samples_sidecar", "origins_torn_tail.csv", "\n".join(origins[:8]) + "\n" + origins[8][:5])
put("samples_sidecar", "sidecar_f2_f5_compact.json",
    json.dumps(json.load(open(os.path.join(WORK, "samples_f2_f5", "samples.libsvm.json"))), separators=(",", ":")))
