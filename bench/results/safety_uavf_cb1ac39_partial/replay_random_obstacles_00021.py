import sys, json, numpy as np
from uvswarm.encounters import generate
from uvswarm.simulate import simulate
sc = generate("random_obstacles", 21, 0, n_drones=[2, 8], n_obstacles=[2, 8], obstacle_radius_m=[3, 10])
res = simulate(sc, "uavf", seed=2720020718, latency_s=0.2, loss_prob=0.2, record_prediction_errors=False)
ev = [e for e in res.events if e["kind"] in ("collision", "obstacle_collision")]
print(sys.argv[1], "n", res.n_drones, "arrived", res.all_arrived, list(res.arrived_s), "events", ev[:5])
res.to_npz(f'/tmp/ro21/res_{sys.argv[1]}.npz')
