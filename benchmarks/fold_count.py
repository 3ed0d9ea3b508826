# fold_count.py INPUT.off OUTPUT.off [DEGREES=120]: the edges whose two faces' normals
# differ by more than DEGREES (a fold: the surface turns back on itself there), in the
# input and in the output, and the output's edges folded that were not in the input, worst
# first, with how far each end moved (% of the input's bounding-box diagonal).
import sys
from collections import defaultdict
import numpy as np


def read_off(path):
    toks = []
    for line in open(path):
        line = line.split('#')[0].strip()
        if line:
            toks += line.split()
    assert toks[0].endswith('OFF'), path + ': not an OFF file'
    nv, nf = int(toks[1]), int(toks[2])
    k = 4
    V = np.array(toks[k:k + 3 * nv], float).reshape(nv, 3)
    k += 3 * nv
    F = []
    for _ in range(nf):
        n = int(toks[k])
        F.append([int(x) for x in toks[k + 1:k + 1 + n]])
        k += 1 + n
    return V, np.array([f for f in F if len(f) == 3])


def edge_cosines(V, F):
    """By interior edge (i < j): the cosine between its two faces' unit normals."""
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    n /= np.maximum(np.linalg.norm(n, axis=1)[:, None], 1e-300)
    faces = defaultdict(list)
    for t, f in enumerate(F):
        for k in range(3):
            a, b = f[k], f[(k + 1) % 3]
            faces[(min(a, b), max(a, b))].append(t)
    return {e: float(n[ts[0]] @ n[ts[1]]) for e, ts in faces.items() if len(ts) == 2}


def main():
    Vi, Fi = read_off(sys.argv[1])
    Vo, Fo = read_off(sys.argv[2])
    limit = np.cos(np.radians(float(sys.argv[3]) if len(sys.argv) > 3 else 120.0))
    ci, co = edge_cosines(Vi, Fi), edge_cosines(Vo, Fo)
    print('folded edges: input %d, output %d' % (sum(c < limit for c in ci.values()), sum(c < limit for c in co.values())))
    diagonal = np.linalg.norm(Vi.max(0) - Vi.min(0))
    new = sorted((c, e) for e, c in co.items() if c < limit and not (ci.get(e, 1.0) < limit))
    for c, (a, b) in new:
        moved = [100 * np.linalg.norm(Vo[v] - Vi[v]) / diagonal if v < len(Vi) else float('nan') for v in (a, b)]
        was = '%.1f' % np.degrees(np.arccos(np.clip(ci[(a, b)], -1, 1))) if (a, b) in ci else 'new edge'
        print('  edge %d-%d: %.1f degrees (input: %s), ends moved %.3f%% and %.3f%%'
              % (a, b, np.degrees(np.arccos(np.clip(c, -1, 1))), was, moved[0], moved[1]))


if __name__ == '__main__':
    main()
