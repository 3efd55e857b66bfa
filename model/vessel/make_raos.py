#!/usr/bin/env python3
"""The built-in service operation vessel's RAOs, from Capytaine (PyPI capytaine 3.0).

A box-shaped hull made in code: 85 m long, 19 m beam, 6 m draft (a service operation vessel
of 80-90 m), its centre of gravity 7 m above the keel, radii of gyration 0.35 B (roll) and
0.25 L (pitch, yaw), 1025 kg/m3 sea water, deep water. Capytaine solves the radiation and
diffraction problems for 37 frequencies (0.15-1.95 rad/s: the 1.7 m panels hold an eighth
of a wavelength up to there) and 13 headings (0-180 deg in
15 deg steps); the RAOs are the motions' response to a unit wave amplitude, with a roll
damping of 5 % of critical added (potential flow has no viscous roll damping).

Written as a WAMIT .4 file (WAMIT v7 manual, section 4.2), dimensional (ULEN = 1):

    PER  BETA  I  |xi|  PHASE  Re(xi)  Im(xi)

PER: wave period in s; BETA: wave heading in degrees, the direction the waves travel, from
+x (the bow) towards +y (port): 180 = head seas, 90 = waves from starboard travelling to
port... I: mode 1-6 = surge, sway, heave (m/m), roll, pitch, yaw (rad/m). Phase convention
of WAMIT: the motion is Re(xi e^{i w t}) for a wave whose elevation at the origin is
Re(A e^{i w t}), PHASE = atan2(Im, Re) in degrees (Capytaine's e^{-i w t} results are
conjugated). Reference point: the centre of gravity, on the waterplane's centre line, 1 m
above the still waterline (x = 0 amidships).

Run: pip install capytaine==3.0 && python3 model/vessel/make_raos.py model/vessel/sov85.4
(about a minute on two cores)
"""
import sys

import numpy as np
import xarray as xr
import capytaine as cpt

L, B, T = 85.0, 19.0, 6.0
KG = 7.0
ROLL_DAMPING_FRACTION = 0.05

cog = (0.0, 0.0, -T + KG)
mesh = cpt.mesh_parallelepiped(size=(L, B, 2 * T), center=(0, 0, 0), resolution=(34, 8, 6)).immersed_part()
lid = cpt.mesh_rectangle(size=(L, B), center=(0, 0, -0.01), resolution=(34, 8), normal=(0, 0, 1))
body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=cog), center_of_mass=cog)
mass = 1025.0 * L * B * T
radii = (0.35 * B, 0.25 * L, 0.25 * L)
inertia = np.zeros((6, 6))
inertia[0, 0] = inertia[1, 1] = inertia[2, 2] = mass
for k, r in enumerate(radii):
    inertia[3 + k, 3 + k] = mass * r * r
dofs = list(body.dofs)
body.inertia_matrix = xr.DataArray(inertia, dims=["influenced_dof", "radiating_dof"],
                                   coords={"influenced_dof": dofs, "radiating_dof": dofs})
body.hydrostatic_stiffness = body.immersed_part().compute_hydrostatic_stiffness()

omega = np.linspace(0.15, 1.95, 37)
headings = np.arange(0.0, 181.0, 15.0)
test = xr.Dataset(coords={"omega": omega, "wave_direction": np.radians(headings),
                          "radiating_dof": dofs, "water_depth": [np.inf], "rho": [1025.0]})
ds = cpt.BEMSolver().fill_dataset(test, body)

# Roll damping: a fraction of critical, 2 ζ √(C44 (I44 + A44(ω))).
c44 = float(body.hydrostatic_stiffness.sel(influenced_dof="Roll", radiating_dof="Roll"))
a44 = ds["added_mass"].sel(influenced_dof="Roll", radiating_dof="Roll")
extra = np.zeros((len(omega), 6, 6))
for k in range(len(omega)):
    extra[k, 3, 3] = 2 * ROLL_DAMPING_FRACTION * np.sqrt(c44 * (inertia[3, 3] + float(a44.isel(omega=k))))
damping = xr.DataArray(extra, dims=["omega", "influenced_dof", "radiating_dof"],
                       coords={"omega": omega, "influenced_dof": dofs, "radiating_dof": dofs})
rao = cpt.post_pro.rao(ds, dissipation=damping)

out = open(sys.argv[1], "w")  # Capytaine logs to stdout
out.write("# sov85: box hull 85 x 19 x 6 m, KG 7 m, Capytaine 3.0, roll damping 5 % of critical\n")
out.write("# WAMIT .4, dimensional: PER(s) BETA(deg) I |xi| PHASE(deg) Re(xi) Im(xi); e^{+iwt}\n")
for w in omega[::-1]:  # WAMIT lists periods in increasing order
    per = 2 * np.pi / w
    for beta in headings:
        for i, dof in enumerate(dofs):
            x = complex(rao.sel(omega=w, wave_direction=np.radians(beta), radiating_dof=dof).values)
            x = x.conjugate()  # Capytaine's e^{-iwt} to WAMIT's e^{+iwt}
            out.write(f"{per:14.6E}{beta:14.6E}{i + 1:6d}{abs(x):14.6E}{np.degrees(np.angle(x)):14.6E}"
                      f"{x.real:14.6E}{x.imag:14.6E}\n")
