"""
The force-closure region in the (μ, θ) plane
============================================

A rigorous set-of-cones sweep (:func:`softgrasp_rs.sweep`) of the thesis's two-finger grasp
over contact angle θ and friction μ at the 30A fingertip's arc length s = 0.399 cm
(R = 3 cm): every cell is an exact force-closure test of 2 × 8 cones. The closed forms'
limits are drawn over it: the region's edge is the bottom-point form (eq. 22); the
centre-point form (eq. 19, a point contact) is more pessimistic.

Extras: ``plot``.
"""

import matplotlib.pyplot as plt
import numpy as np

import softgrasp_rs as sg
from softgrasp_rs import thesis
from softgrasp_rs.plot import REGION_STYLE

theta = np.radians(np.linspace(0, 80, 161))  # radians in the API
mu = np.linspace(0.05, 1.5, 146)
s = thesis.fingertip("30A").arc_length
res = sg.sweep(theta, mu, s, thesis.RADIUS, "set_of_cones")
print(res.force_closure.shape, f"{res.force_closure.mean():.1%} of the cells in force closure")

fig, ax = plt.subplots(figsize=(6, 4.2))
extent = (mu[0], mu[-1], 0, 80)
ax.imshow(res.force_closure[:, :, 0], extent=extent, **REGION_STYLE)  # the CLI figure's look
for model, style in [("bottom", "-."), ("centre", "--")]:
    t = sg.theta_max(mu, s, thesis.RADIUS, model)[:, 0]
    ax.plot(mu, np.degrees(t), ls=style, label=f"θ_max, {model} point")
ax.set_xlabel("friction coefficient μ (dimensionless)")
ax.set_ylabel("contact angle θ (degrees)")
ax.set_title(f"green: force closure (set of cones), s = {s} cm, R = {thesis.RADIUS:g} cm")
ax.legend(loc="upper left")
fig.tight_layout()
