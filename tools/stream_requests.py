"""JSON lines for `safe-mra filter --stream` throughput: N requests for the paper's 5-link MRA
(N_ep = 6) moving along a smooth path inside one ellipsoid, as a controller would send them.
    python3 tools/stream_requests.py 200000 > target/stream.jsonl
    time target/release/safe-mra filter --stream < target/stream.jsonl | cat > /dev/null
"""
import json
import math
import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 200000
out = sys.stdout
for k in range(n):
    t = k * 0.01
    req = {
        "robot": {"model": "mra", "links": [0.5] * 5},
        "base": [1 + 0.1 * math.sin(t), 1.0, 0.2],
        "angles": [0.3 * math.sin(t + i) for i in range(5)],
        "ellipsoid": {"center": [1.5, 1.0, 1.0], "matrix": [[0.3, 0, 0], [0, 0.3, 0], [0, 0, 0.3]]},
        "nominal": [2.0 * math.cos(t + i) for i in range(7)],
    }
    out.write(json.dumps(req))
    out.write("\n")
