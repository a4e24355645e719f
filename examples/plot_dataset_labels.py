"""
A grasp dataset: least-μ histogram and the best grasps
======================================================

Dex-Net-style antipodal candidates on a capsule mesh (:func:`softgrasp_rs.sample_antipodal`),
labelled in the Rust kernel on all cores (:func:`softgrasp_rs.evaluate_grasps`: validity,
force closure, ε) and with the least friction coefficient that closes each grasp
(:func:`softgrasp_rs.min_friction`), binned as graspnetAPI does
(:func:`softgrasp_rs.graspnet_labels`). The same job on the command line is
``softgrasp grasp capsule.obj --sample 300 --fingertip ball:0.2 --depth 0.05 --min-mu`` and
``softgrasp plot labels.npz``.

Extras: ``mesh`` and ``plot``.
"""

import matplotlib.pyplot as plt
import numpy as np
import trimesh

import softgrasp_rs as sg
from softgrasp_rs.plot import grasp_figure

obj = sg.Object.from_trimesh(trimesh.creation.capsule(height=3.0, radius=1.0))
tip = sg.Fingertip.ball(0.2, profile="hertz")
poses = sg.sample_antipodal(obj, 300, mu=0.5, seed=0)  # (B, 2, 4, 4)
lab = sg.evaluate_grasps(obj, tip, poses, 0.05, 0.5)
least = sg.min_friction(obj, tip, poses, 0.05, mu_max=2.0)
print(f"{lab.valid.sum()} valid, {lab.force_closure.sum()} in force closure at mu = 0.5")
print("graspnetAPI bins:", np.unique(sg.graspnet_labels(least), return_counts=True))

fig, ax = plt.subplots(figsize=(5.5, 3.5))
ok = lab.valid & np.isfinite(least)
ax.hist(least[ok], bins=30, color="0.4")
ax.set_xlabel("least μ for force closure (dimensionless)")
ax.set_ylabel("grasps (count)")
ax.set_title(f"capsule mesh: {ok.sum()} of {len(poses)} grasps close with μ ≤ 2")
fig.tight_layout()

# %%
# The three grasps of largest ε, one panel each:
best = np.argsort(-np.where(lab.valid, lab.epsilon, -1.0))[:3]
titles = [f"grasp {i}: ε = {lab.epsilon[i]:.4f}\nleast μ = {least[i]:.3f}" for i in best]
fig = grasp_figure(obj, tip, poses[best], 0.05, 0.5, titles=titles)
