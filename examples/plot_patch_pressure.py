"""
Contact patches and their pressure weights
==========================================

One ball fingertip (r = 1 cm) pressed 0.2 cm into a cylinder's side (R = 3 cm) under the
three pressure profiles: uniform, Hertz (eq. 14–15) and Winkler (eq. 16). The patch is
longer along the axis than around it (the cylinder curves one way only); each sample's weight
is its share of the normal load, and the weights sum to one.

Extras: ``plot``.
"""

import matplotlib.pyplot as plt

import softgrasp_rs as sg

obj = sg.Object.cylinder(3.0, 10.0)
pose = sg.approach_pose([0, 0, 0], [1, 0, 0], standoff=5.0, up=[0, 1, 0])  # along +x from x = -5
fig, axes = plt.subplots(1, 3, figsize=(10, 3.6), sharey=True)
for ax, profile in zip(axes, ("uniform", "hertz", "winkler"), strict=True):
    p = sg.contact_patch(obj, sg.Fingertip.ball(1.0, profile), pose, 0.2, max_points=129)
    sc = ax.scatter(p.points[:, 1], p.points[:, 2], c=p.weights, s=18, cmap="viridis")
    ax.set_title(f"{profile}: {len(p)} samples, area {p.area:.3f} cm²", fontsize=9)
    ax.set_xlabel("y, around the cylinder (cm)")
    ax.set_aspect("equal")
    fig.colorbar(sc, ax=ax, shrink=0.8, label="load share (dimensionless)")
    print(f"{profile:>8}: weights sum to {p.weights.sum():.12f}")
axes[0].set_ylabel("z, along the axis (cm)")
fig.tight_layout()
