"""
A sweep on a Dask cluster
=========================

The same rigorous sweep on a local Dask cluster (``scheduler=`` takes a
``dask.distributed.Client`` or a ``tcp://host:port`` address; see :doc:`/cluster`), compared
cell by cell with the run on this process's threads: every cell is a pure function of its
indices, so the answers are identical.

Extras: ``dask`` and ``plot``.
"""

import matplotlib.pyplot as plt
import numpy as np
from dask.distributed import Client, LocalCluster

import softgrasp_rs as sg
from softgrasp_rs import thesis

theta = np.radians(np.linspace(0, 90, 91))
mu = np.linspace(0.05, 1.5, 59)
s = np.linspace(0.0, 1.0, 6)  # cm
cluster = LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=":0")
with cluster, Client(cluster) as client:
    on_dask = sg.sweep(theta, mu, s, thesis.RADIUS, "set_of_cones", scheduler=client)
local = sg.sweep(theta, mu, s, thesis.RADIUS, "set_of_cones")
assert np.array_equal(on_dask.force_closure, local.force_closure)
print(f"{on_dask.force_closure.size} cells, identical on Dask and locally")

# θ_max per (μ, s), read off the sweep: the last θ in force closure
fc = on_dask.force_closure
last = np.where(fc.any(axis=0), fc.shape[0] - 1 - np.argmax(fc[::-1], axis=0), 0)
fig, ax = plt.subplots(figsize=(5.5, 3.8))
for k, sk in enumerate(s):
    ax.plot(mu, np.degrees(theta[last[:, k]]), label=f"s = {sk:.1f} cm")
ax.set_xlabel("friction coefficient μ (dimensionless)")
ax.set_ylabel("θ_max on the 1° grid (degrees)")
ax.set_title(f"sweep on a Dask cluster, R = {thesis.RADIUS:g} cm")
ax.legend(fontsize=8)
fig.tight_layout()
