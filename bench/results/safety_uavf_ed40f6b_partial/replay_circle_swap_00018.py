import sys, json, numpy as np
from uvswarm.encounters import generate
from uvswarm.simulate import simulate
code = sys.argv[1]
sc = generate("circle_swap", 18, 0, n_drones=[4, 128])
res = simulate(sc, "uavf", seed=1751224595, latency_s=0.2, loss_prob=0.2, record_prediction_errors=False)
ev = [e for e in res.events if e["kind"] in ("collision", "obstacle_collision")]
out = {"code": code, "n": res.n_drones, "events": ev[:20], "all_arrived": res.all_arrived,
       "makespan": float(np.nanmax(res.arrived_s)) if res.all_arrived else None}
json.dump(out, open(f'/tmp/cs18/out_{code}.json','w'), indent=1, default=str)
res.to_npz(f'/tmp/cs18/res_{code}.npz')
