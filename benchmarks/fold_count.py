# fold_count.py INPUT.off OUTPUT.off [DEGREES=120]: the edges whose two faces' normals
# differ by more than DEGREES (a fold: the surface turns back on itself there), in the
# input and in the output, and the output's edges folded that were not in the input, worst
# first, with how far each end moved (% of the input's bounding-box diagonal).
import os
import signal
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from shape_measure import edge_cosines, read_off  # noqa: E402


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
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # piped into head: no traceback
    main()
