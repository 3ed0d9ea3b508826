# shape_measure.py INPUT.off OUTPUT.off REPORT.json: one row of benchmarks/shape_table.sh:
# smallest angle, fraction of triangles under 30 degrees, h (from the report), feature
# distance (sharp edges at 60 degrees, sampled, both ways, % of the output's diagonal), and the
# input's feature wedge: the smallest angle a face makes between two of its sharp edges.
import json, sys, numpy as np
def read_off(p):
    t = open(p).read().split('\n')
    toks = []
    for l in t:
        l = l.split('#')[0].strip()
        if l: toks += l.split()
    assert toks[0].endswith('OFF')
    nv, nf = int(toks[1]), int(toks[2]); k = 4
    V = np.array(toks[k:k+3*nv], float).reshape(nv, 3); k += 3*nv
    F = []
    for _ in range(nf):
        n = int(toks[k]); F.append([int(x) for x in toks[k+1:k+1+n]]); k += 1 + n
    return V, np.array(F)
def angles(V, F):
    a, b, c = V[F[:,0]], V[F[:,1]], V[F[:,2]]
    def ang(o, x, y):
        u, v = x - o, y - o
        return np.degrees(np.arctan2(np.linalg.norm(np.cross(u, v), axis=1), (u*v).sum(1)))
    return np.minimum(np.minimum(ang(a,b,c), ang(b,c,a)), ang(c,a,b))
def edge_cosines(V, F):
    """By interior edge (i < j): the cosine between its two faces' unit normals."""
    n = np.cross(V[F[:,1]]-V[F[:,0]], V[F[:,2]]-V[F[:,0]]); n /= np.maximum(np.linalg.norm(n, axis=1)[:,None], 1e-300)
    e = {}
    for fi, f in enumerate(F):
        for k in range(3):
            a, b = f[k], f[(k+1)%3]; key = (min(a,b), max(a,b)); e.setdefault(key, []).append(fi)
    return {key: float(np.dot(n[fs[0]], n[fs[1]])) for key, fs in e.items() if len(fs) == 2}
def sharp_edges(V, F, deg=60):
    c = np.cos(np.radians(deg))
    return np.array([key for key, cos in edge_cosines(V, F).items() if cos < c]).reshape(-1, 2)
def seg_dist(P, A, B):  # distance from points P to the nearest segment AB (brute force, chunked)
    best = np.full(len(P), np.inf)
    AB = B - A; L = np.maximum((AB*AB).sum(1), 1e-300)
    for s in range(0, len(P), 512):
        p = P[s:s+512][:,None,:]
        t = np.clip(((p - A[None])*AB[None]).sum(2) / L[None], 0, 1)
        q = A[None] + t[...,None]*AB[None]
        best[s:s+512] = np.sqrt(((p - q)**2).sum(2)).min(1)
    return best
def samples(V, E, per=4):
    t = (np.arange(per) + 0.5) / per
    A, B = V[E[:,0]], V[E[:,1]]
    return (A[:,None,:] + t[None,:,None]*(B-A)[:,None,:]).reshape(-1, 3)
def wedge(V, F, E):  # the smallest angle of a face at a vertex between two of its sharp edges
    S = {(min(a, b), max(a, b)) for a, b in E}; w = 180.0
    for f in F:
        for k in range(3):
            a, b, c = f[k], f[(k+1)%3], f[(k+2)%3]
            if (min(a,b), max(a,b)) in S and (min(a,c), max(a,c)) in S:
                u, v = V[b] - V[a], V[c] - V[a]
                w = min(w, np.degrees(np.arctan2(np.linalg.norm(np.cross(u, v)), np.dot(u, v))))
    return w
if __name__ == '__main__':
    Vi, Fi = read_off(sys.argv[1]); Vo, Fo = read_off(sys.argv[2]); r = json.load(open(sys.argv[3]))
    diag = np.linalg.norm(Vo.max(0) - Vo.min(0))
    ai, ao = angles(Vi, Fi), angles(Vo, Fo)
    Ei, Eo = sharp_edges(Vi, Fi), sharp_edges(Vo, Fo)
    fd = 0.0
    if len(Ei) and len(Eo):
        fd = max(seg_dist(samples(Vo, Eo), Vi[Ei[:,0]], Vi[Ei[:,1]]).max(), seg_dist(samples(Vi, Ei), Vo[Eo[:,0]], Vo[Eo[:,1]]).max()) * 100 / diag
    elif len(Ei) != len(Eo): fd = float('inf')
    print("%6.1f %6.1f %5.2f %5.2f %6.2f %7.2f %5d %5d %4d %5d %6.1f" % (ai.min(), ao.min(), (ai < 30).mean(), (ao < 30).mean(),
          r['output']['hausdorff_percent'], fd, len(Ei), len(Eo), r['corners'], r['creases'], wedge(Vi, Fi, Ei)))
