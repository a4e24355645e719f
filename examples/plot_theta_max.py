"""
θ_max against μ for the thesis's fingertips
===========================================

The largest contact angle θ at which the symmetric two-finger grasp of the thesis's cylinder
(R = 3 cm) is still in force closure, against the friction coefficient μ, at the measured
contact-arc length s of each fingertip (tables 3, 4, 8). The rigorous set-of-cones test
(:func:`softgrasp_rs.theta_max`, bisection to 1e-6 rad) lies on the bottom-point closed form
(eq. 22) and above the centre-point one (eq. 19); the dots are the measured slip angles.

Extras: ``plot``.
"""

import matplotlib.pyplot as plt
import numpy as np

import softgrasp_rs as sg
from softgrasp_rs import thesis

mu = np.linspace(0.05, 1.5, 60)
tips = thesis.FINGERTIPS[1:]  # 30A and 15A: the soft fingertips
fig, axes = plt.subplots(1, len(tips), figsize=(9, 3.8), sharey=True)
for ax, tip in zip(axes, tips, strict=True):
    for model, style in [
        ("set_of_cones", dict(color="0.6", lw=5, alpha=0.6, label="set of cones (rigorous)")),
        ("bottom", dict(color="tab:green", ls="-.", label="bottom point (eq. 22)")),
        ("centre", dict(color="tab:blue", ls="--", label="centre point (eq. 19)")),
    ]:
        t = sg.theta_max(mu, tip.arc_length, thesis.RADIUS, model)[:, 0]  # radians
        ax.plot(mu, np.degrees(t), **style)
    ax.plot(tip.mu, tip.slip_angle_deg, "o", color="tab:red", label="measured slip (table 4)")
    ax.set_title(f"{tip.name}: s = {tip.arc_length} cm, R = {thesis.RADIUS:g} cm")
    ax.set_xlabel("friction coefficient μ (dimensionless)")
    ax.grid(alpha=0.3)
axes[0].set_ylabel("θ_max (degrees)")
axes[0].legend(fontsize=8)
fig.tight_layout()

# %%
# The same limit for one fingertip, as a number (degrees; the thesis's Table 8 prints 43.5°):
tip = thesis.fingertip("30A")
print(f"{np.degrees(sg.theta_max(tip.mu, tip.arc_length, thesis.RADIUS)[0, 0]):.4f} deg")
