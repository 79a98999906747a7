import sys, json, numpy as np
from uvswarm.encounters import generate
from uvswarm.simulate import simulate
sc = generate("circle_swap", 3, 0, n_drones=[4, 128])
res = simulate(sc, "uavf", seed=int(sys.argv[2]), latency_s=0.2, loss_prob=0.2, record_prediction_errors=False)
ev = [e for e in res.events if e["kind"] in ("collision", "obstacle_collision")]
out = {"code": sys.argv[1], "n": res.n_drones, "events": ev[:20], "all_arrived": bool(res.all_arrived),
       "makespan": float(np.nanmax(res.arrived_s)) if res.all_arrived else None}
json.dump(out, open(f'/tmp/cs3/out_{sys.argv[1]}.json','w'), indent=1, default=str)
