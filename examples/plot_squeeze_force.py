"""
Squeeze force against contact angle
===================================

The forward question: how hard must each finger squeeze to hold the thesis's cylinder
(W = 0.2502 N, R = 3 cm) at contact angle θ? :func:`softgrasp_rs.min_normal_force` under the
centre-point model (eq. 30), the thesis's resultant cone (eq. 28–29) and the set of cones with
the pressure left free (an LP). The force grows without bound as θ approaches the model's
θ_max.

Extras: ``plot``.
"""

import matplotlib.pyplot as plt
import numpy as np

import softgrasp_rs as sg
from softgrasp_rs import thesis

tip = thesis.fingertip("30A")
theta = np.radians(np.linspace(0, 40, 81))
fig, ax = plt.subplots(figsize=(5.5, 3.8))
for model in ("centre", "resultant", "set_of_cones_free"):
    n = sg.min_normal_force(
        thesis.WEIGHT, tip.mu, theta, tip.arc_length, thesis.RADIUS, model=model
    )
    ax.plot(np.degrees(theta), n, label=model)
ax.axvline(tip.slip_angle_deg, color="0.5", ls=":", label="measured slip (table 4)")
ax.set_ylim(0, 2.0)
ax.set_xlabel("contact angle θ (degrees)")
ax.set_ylabel("least squeeze per finger (N)")
ax.set_title(f"{tip.name}: μ = {tip.mu}, s = {tip.arc_length} cm, W = {thesis.WEIGHT:.4f} N")
ax.legend(fontsize=8)
fig.tight_layout()
