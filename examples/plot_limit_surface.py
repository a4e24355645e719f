"""
A soft contact's limit surface
==============================

At normal force N a patch's set of cones bounds the tangential force and the torque about
the normal it can transmit: its limit surface (:func:`softgrasp_rs.limit_surface`, exact
support points) and the minimax ellipsoid ``(f_x² + f_y²)/F² + τ²/T² = 1`` fitted to it, the
cone MuJoCo's ``condim=4`` elliptic friction uses (:func:`softgrasp_rs.mujoco_friction`).
Here a ball fingertip (r = 1 cm, Hertz pressure) pressed 0.2 cm into a 3 cm cylinder's side,
μ = 0.8, N = 2 N; every support point drawn against its tangential force's size.

Extras: ``plot``.
"""

import matplotlib.pyplot as plt
import numpy as np

import softgrasp_rs as sg

obj = sg.Object.cylinder(3.0, 10.0)  # radius 3 cm, axis z
pose = sg.approach_pose([0, 0, 0], [1, 0, 0], standoff=5.0, up=[0, 1, 0])  # along +x from x = -5
patch = sg.contact_patch(obj, sg.Fingertip.ball(1.0, "hertz"), pose, 0.2)
ls = sg.limit_surface(patch, 0.8, normal_force=2.0, n_directions=256)
print(
    f"tau_max = {ls.tau_max:.4f} N·cm, ellipsoid F = {ls.force_max:.3f} N, "
    f"T = {ls.torque_max:.4f} N·cm, worst radial error {ls.fit_error:.1%}"
)

fx, fy, tau = ls.samples.T
ft = np.sign(fx) * np.hypot(fx, fy)  # the tangential force's size, signed by f_x
fig, ax = plt.subplots(figsize=(5, 4))
ax.plot(ft, tau, ".", ms=4, label="exact support points (all directions)")
a = np.linspace(0, 2 * np.pi, 200)
ax.plot(ls.force_max * np.cos(a), ls.torque_max * np.sin(a), "--", label="fitted ellipsoid")
ax.set_xlabel("tangential force ±|f_t| (N)")
ax.set_ylabel("torque about the normal τ (N·cm)")
ax.set_title("limit surface of a Hertz patch, μ = 0.8, N = 2 N")
ax.legend(fontsize=8)
fig.tight_layout()
