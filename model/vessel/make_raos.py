#!/usr/bin/env python3
"""The built-in service operation vessel's RAOs, from Capytaine (PyPI capytaine 3.0).

The hull is `sov88.toml` (its form, mass and roll damping, each with its source): a panel
mesh of its port half, mirrored about the centre plane, with a lid on the waterplane against
irregular frequencies. Capytaine solves the radiation and diffraction problems in deep water
for 13 headings (0-180 deg in 15 deg steps) and for frequencies 0.15-1.95 rad/s in
0.05 rad/s steps (the 1.9 m panels hold an eighth of a wavelength up to there), refined to
0.01 rad/s within 0.15 rad/s of the roll resonance so that its half-power band holds at
least 3 of them. The RAOs are the motions' response to a unit wave amplitude, with the
hull's roll damping (a fraction of critical, 2 z sqrt(C44 (I44 + A44(w)))) added to the
potential-flow damping.

Written as a WAMIT .4 file (WAMIT v7 manual, section 4.2), dimensional (ULEN = 1):

    PER  BETA  I  |xi|  PHASE  Re(xi)  Im(xi)

PER: wave period in s; BETA: wave heading in degrees, the direction the waves travel, from
+x (the bow) towards +y (port): 180 = head seas, 90 = waves from starboard travelling to
port. I: mode 1-6 = surge, sway, heave (m/m), roll, pitch, yaw (rad/m). Phase convention
of WAMIT: the motion is Re(xi e^{i w t}) for a wave whose elevation at the origin is
Re(A e^{i w t}), PHASE = atan2(Im, Re) in degrees (Capytaine's e^{-i w t} results are
conjugated). Reference point: the centre of gravity (the vessel frame's origin).

The header's `# hydrostatics` and `# roll` lines give what Capytaine computed of the hull
(displacement, centre of buoyancy, GM, C44, I44, the roll added inertia and the undamped
natural period): tests/raos.rs checks them against its own integration of the hull's
sections. A second file (argument 2) holds the RAOs at headings 195-345 deg, solved as
such, for the test of the mirroring.

Run: pip install capytaine==3.0 && python3 model/vessel/make_raos.py model/vessel/sov88.4 \
         tests/data/sov88-mirrored.4    (a few minutes on two cores)
"""
import os
import sys
import tomllib

import numpy as np
import xarray as xr
import capytaine as cpt

HERE = os.path.dirname(os.path.abspath(__file__))
hull = tomllib.load(open(os.path.join(HERE, "sov88.toml"), "rb"))
B, T, R = hull["beam_m"], hull["draft_m"], hull["bilge_radius_m"]
RHO, G = hull["water_density_kg_m3"], 9.81


def half_breadth(x):
    """The waterline's half-breadth at x, in m (sov88.toml's form)."""
    xs, xa, xf, xb = hull["stern_x_m"], hull["aft_shoulder_x_m"], hull["fore_shoulder_x_m"], hull["bow_x_m"]
    if x >= xf:
        s = (x - xf) / (xb - xf)
        return 0.5 * B * (1.0 - s * s)
    if x <= xa:
        s = (xa - x) / (xa - xs)
        return 0.5 * B * (1.0 - (1.0 - hull["transom_half_breadth_fraction"]) * s * s)
    return 0.5 * B


def keel_depth(x):
    """The keel's depth below the waterline at x, in m: the draft, rising linearly aft of the
    aft shoulder to the transom's."""
    xs, xa = hull["stern_x_m"], hull["aft_shoulder_x_m"]
    if x >= xa:
        return T
    s = (xa - x) / (xa - xs)
    return T * (1.0 - (1.0 - hull["transom_draft_fraction"]) * s)


def section(x, n_bottom=4, n_arc=4, n_side=3):
    """The port half of the section at x: (y, z) from the keel's centre to the waterline, a
    flat bottom, the bilge's quarter circle (its radius at most the half-breadth and the
    keel's depth) and a vertical side."""
    b, t = half_breadth(x), keel_depth(x)
    r = min(R, b, t)
    pts = [((b - r) * k / n_bottom, -t) for k in range(n_bottom)]
    for k in range(n_arc):
        a = -0.5 * np.pi + 0.5 * np.pi * k / n_arc
        pts.append((b - r + r * np.cos(a), -t + r + r * np.sin(a)))
    for k in range(n_side + 1):
        pts.append((b, -t + r + (t - r) * k / n_side))
    return pts


def half_mesh():
    xs, xb = hull["stern_x_m"], hull["bow_x_m"]
    n = 46
    stations = np.linspace(xs, xb, n + 1)
    verts, faces = [], []
    rows = []
    for x in stations:
        row = []
        for y, z in section(x):
            row.append(len(verts))
            verts.append((x, y, z))
        rows.append(row)
    for i in range(n):
        a, b = rows[i], rows[i + 1]
        for k in range(len(a) - 1):
            # Outward normal (into the water): ordered so that (p1 - p0) x (p2 - p0) points out.
            faces.append([a[k], a[k + 1], b[k + 1], b[k]])
    # The transom: a fan from the waterline's centre.
    c = len(verts)
    verts.append((xs, 0.0, 0.0))
    a = rows[0]
    for k in range(len(a) - 1):
        faces.append([c, a[k + 1], a[k], a[k]])
    return cpt.Mesh(np.array(verts), np.array(faces), name="sov88 port half")


half = half_mesh()
mesh = cpt.ReflectionSymmetricMesh(half=half, plane="xOz")
lid = mesh.generate_lid(z=-0.01, faces_max_radius=2.0)
# Capytaine's frame: the still waterline at z = 0. The RAOs' reference point: the centre of gravity.
cog = (0.0, 0.0, hull["kg_m"] - T)
body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=cog),
                        center_of_mass=cog)
volume = float(body.disp_volume)
cob = np.asarray(body.center_of_buoyancy)
mass = RHO * volume
assert abs(cob[0]) < 0.05, f"centre of buoyancy at x = {cob[0]:.3f} m: move the stations"
assert volume > 0, "the mesh's normals point inwards"
radii = (hull["roll_radius_of_gyration_m"], hull["pitch_radius_of_gyration_m"], hull["yaw_radius_of_gyration_m"])
inertia = np.zeros((6, 6))
inertia[0, 0] = inertia[1, 1] = inertia[2, 2] = mass
for k, r in enumerate(radii):
    inertia[3 + k, 3 + k] = mass * r * r
dofs = list(body.dofs)
body.inertia_matrix = xr.DataArray(inertia, dims=["influenced_dof", "radiating_dof"],
                                   coords={"influenced_dof": dofs, "radiating_dof": dofs})
# Hydrostatics about the centre of gravity, in the waterline's frame.
stiffness = body.compute_hydrostatic_stiffness(rho=RHO, g=G)
body.hydrostatic_stiffness = stiffness
c44 = float(stiffness.sel(influenced_dof="Roll", radiating_dof="Roll"))
gm = c44 / (RHO * G * volume)
if "--hydrostatics" in sys.argv:
    print(f"volume {volume:.1f} m3, cob {cob}, GM {gm:.3f} m, c44 {c44:.4e}, faces {mesh.nb_faces}")
    sys.exit(0)
headings = np.arange(0.0, 181.0, 15.0)
solver = cpt.BEMSolver()


def solve(omega, headings):
    test = xr.Dataset(coords={"omega": omega, "wave_direction": np.radians(headings),
                              "radiating_dof": dofs, "water_depth": [np.inf], "rho": [RHO], "g": [G]})
    return solver.fill_dataset(test, body, progress_bar=False)


def roll_added_inertia(w):
    ds = solve(np.array([w]), [90.0])
    return float(ds["added_mass"].sel(influenced_dof="Roll", radiating_dof="Roll").squeeze())


# The roll resonance, from the added inertia at a first guess of it.
w_n = np.sqrt(c44 / inertia[3, 3])
for _ in range(4):
    a44 = roll_added_inertia(w_n)
    w_n = np.sqrt(c44 / (inertia[3, 3] + a44))
coarse = np.round(np.arange(0.15, 1.951, 0.05), 4)
fine = np.round(np.arange(np.round(w_n, 2) - 0.15, np.round(w_n, 2) + 0.151, 0.01), 4)
omega = np.unique(np.concatenate([coarse, fine]))


def raos(ds):
    a44 = ds["added_mass"].sel(influenced_dof="Roll", radiating_dof="Roll").squeeze()
    extra = np.zeros((len(ds.omega), 6, 6))
    for k in range(len(ds.omega)):
        extra[k, 3, 3] = 2 * hull["roll_damping_fraction"] * np.sqrt(c44 * (inertia[3, 3] + float(a44.isel(omega=k))))
    damping = xr.DataArray(extra, dims=["omega", "influenced_dof", "radiating_dof"],
                           coords={"omega": ds.omega.values, "influenced_dof": dofs, "radiating_dof": dofs})
    return cpt.post_pro.rao(ds, dissipation=damping)


def write(path, rao, omega, headings, header):
    with open(path, "w") as out:  # Capytaine logs to stdout
        out.write(header)
        out.write("# WAMIT .4, dimensional: PER(s) BETA(deg) I |xi| PHASE(deg) Re(xi) Im(xi); e^{+iwt}\n")
        for w in omega[::-1]:  # WAMIT lists periods in increasing order
            per = 2 * np.pi / w
            for beta in headings:
                for i, dof in enumerate(dofs):
                    x = complex(rao.sel(omega=w, wave_direction=np.radians(beta), radiating_dof=dof).squeeze().values)
                    x = x.conjugate()  # Capytaine's e^{-iwt} to WAMIT's e^{+iwt}
                    out.write(f"{per:14.6E}{beta:14.6E}{i + 1:6d}{abs(x):14.6E}{np.degrees(np.angle(x)):14.6E}"
                              f"{x.real:14.6E}{x.imag:14.6E}\n")


ds = solve(omega, headings)
rao = raos(ds)
a44_n = roll_added_inertia(w_n)
header = (
    f"# sov88: the hull of model/vessel/sov88.toml ({mesh.nb_faces} panels), Capytaine {cpt.__version__},"
    f" deep water, roll damping {100 * hull['roll_damping_fraction']:g} % of critical\n"
    f"# hydrostatics: volume_m3 = {volume:.3f}, cob_m = [{cob[0]:.4f}, {cob[1]:.4f}, {cob[2]:.4f}],"
    f" gm_m = {gm:.4f}, c44_n_m = {c44:.6e}, i44_kg_m2 = {inertia[3, 3]:.6e}\n"
    f"# roll: a44_kg_m2 = {a44_n:.6e}, natural_period_s = {2 * np.pi / w_n:.4f}\n"
)
write(sys.argv[1], rao, omega, headings, header)
print(f"volume {volume:.1f} m3, cob {cob}, GM {gm:.3f} m, roll period {2 * np.pi / w_n:.2f} s, "
      f"A44/I44 {a44_n / inertia[3, 3]:.3f}, {len(omega)} frequencies", file=sys.stderr)
if len(sys.argv) > 2:
    mirrored = np.arange(195.0, 346.0, 30.0)
    ds2 = solve(omega[::3], mirrored)
    write(sys.argv[2], raos(ds2), omega[::3], mirrored,
          "# sov88 at headings 195-345 deg, solved as such (tests/raos.rs: the mirroring)\n")
