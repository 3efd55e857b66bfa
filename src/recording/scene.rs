//! The 3D scene: static meshes and turbine, and per frame the parent-relative link
//! transforms, the luff cylinder between its anchors, the tip trail and the contact force,
//! buffered and sent as columns like the plots.

use std::collections::VecDeque;

use nalgebra::{Isometry3, Point3, Vector3};
use rerun::{RecordingStream, TimeColumn};

use crate::base::error::Result;
use crate::model::{Model, BOOM_ANCHOR_LINK, KING_ANCHOR_LINK};
use crate::sim::simulation::Outputs;

use super::{rerun_error, send_in_order, TIMELINE};

/// The moving links in entity-path order (each the parent of the next), with their paths.
pub const CHAIN: [(&str, &str); 5] = [
    ("vessel", "world/vessel"),
    ("tower", "world/vessel/tower"),
    ("king", "world/vessel/tower/king"),
    ("boom", "world/vessel/tower/king/boom"),
    ("telescope", "world/vessel/tower/king/boom/telescope"),
];

/// Mesh colours in `CHAIN` order (RGB).
const COLOURS: [[u8; 3]; 5] = [
    [120, 130, 145],
    [235, 190, 40],
    [240, 140, 30],
    [245, 165, 35],
    [250, 205, 90],
];

/// The luff cylinder's entity (its endpoints are in the vessel frame).
pub const LUFF_CYLINDER: &str = "world/vessel/luff_cylinder";
/// Length of the tip trail, in s.
const TRAIL_S: f64 = 20.0;
/// Spacing of the tip trail's points, in s (the trail is re-logged only when it grows).
const TRAIL_PERIOD_S: f64 = 0.2;
/// Contact force arrow scale: metres per newton.
const ARROW_M_PER_N: f64 = 1.0 / 10_000.0;

fn v32(p: &Vector3<f64>) -> [f32; 3] {
    [p.x as f32, p.y as f32, p.z as f32]
}

/// A pose as a rerun transform (quaternion x, y, z, w).
fn transform(pose: &Isometry3<f64>) -> rerun::Transform3D {
    let (t, q) = parts(pose);
    rerun::Transform3D::from_translation_rotation(t, rerun::Quaternion::from_xyzw(q))
}

fn parts(pose: &Isometry3<f64>) -> ([f32; 3], [f32; 4]) {
    let q = pose.rotation;
    (
        v32(&pose.translation.vector),
        [q.i as f32, q.j as f32, q.k as f32, q.w as f32],
    )
}

/// A hull's surface as a mesh, flat-shaded (each triangle its own vertices and normal).
fn hull_mesh(hull: &crate::model::hull::Hull) -> rerun::Mesh3D {
    let tris = hull.form.surface_triangles(60);
    let mut positions = Vec::with_capacity(3 * tris.len());
    let mut normals = Vec::with_capacity(3 * tris.len());
    for t in &tris {
        let [a, b, c] = t.map(Vector3::from);
        let n = (b - a)
            .cross(&(c - a))
            .try_normalize(1e-12)
            .unwrap_or(Vector3::z());
        for p in [a, b, c] {
            positions.push(v32(&p));
            normals.push(v32(&n));
        }
    }
    rerun::Mesh3D::new(positions).with_vertex_normals(normals)
}

/// Buffers 3D frames at its rate between sends.
pub struct SceneColumns {
    links: [usize; 5],
    anchors: [usize; 2],
    period_s: f64,
    /// The ticks at which the next frame and the next trail point are due.
    next_tick: u64,
    next_trail_tick: u64,
    trail: VecDeque<[f32; 3]>,
    /// The frames since the last send.
    pending: SceneBatch,
}

impl SceneColumns {
    /// Logs the static scene under `root` and buffers frames at `rate_hz`.
    pub fn new(
        rec: &RecordingStream,
        model: &Model,
        root: &str,
        rate_hz: f64,
    ) -> Result<SceneColumns> {
        let m = &model.mechanism;
        let mut links = [0; 5];
        for (l, (name, _)) in links.iter_mut().zip(CHAIN) {
            *l = m.link_index(name)?;
        }
        let scene = SceneColumns {
            links,
            anchors: [
                m.link_index(KING_ANCHOR_LINK)?,
                m.link_index(BOOM_ANCHOR_LINK)?,
            ],
            period_s: 1.0 / rate_hz,
            next_tick: 0,
            next_trail_tick: 0,
            trail: VecDeque::new(),
            pending: SceneBatch::empty(root.to_string()),
        };
        scene.log_static(rec, model)?;
        Ok(scene)
    }

    fn path(&self, p: &str) -> String {
        self.pending.path(p)
    }

    /// Meshes with their origins, the turbine, and the styles of the moving primitives.
    fn log_static(&self, rec: &RecordingStream, model: &Model) -> Result<()> {
        let log = |path: String, a: &dyn rerun::AsComponents| {
            rec.log_static(path, a).map_err(rerun_error)
        };
        log(
            self.path("world"),
            &rerun::ViewCoordinates::RIGHT_HAND_Z_UP(),
        )?;
        // A second run in the same recording (the cross-check) is drawn translucent.
        let alpha = if self.pending.root.is_empty() || self.pending.root == "multibody/" {
            255
        } else {
            110
        };
        for (i, (_, path)) in CHAIN.iter().enumerate() {
            if i == 0 {
                if let Some(hull) = &model.layout.hull {
                    // The layout's hull in place of the URDF's vessel mesh, and its waterline.
                    let [r, g, b] = COLOURS[0];
                    log(
                        self.path(&format!("{path}/mesh")),
                        &hull_mesh(hull).with_albedo_factor(
                            rerun::datatypes::Rgba32::from_unmultiplied_rgba(r, g, b, alpha),
                        ),
                    )?;
                    let z = -hull.form.cog_above_waterline_m() as f32;
                    let mut outline: Vec<[f32; 3]> = hull
                        .form
                        .outline_m(96)
                        .iter()
                        .map(|&[x, y]| [x as f32, y as f32, z])
                        .collect();
                    outline.push(outline[0]);
                    log(
                        self.path(&format!("{path}/waterline")),
                        &rerun::LineStrips3D::new([outline])
                            .with_radii([0.08])
                            .with_colors([rerun::Color::from_rgb(40, 120, 200)]),
                    )?;
                    continue;
                }
            }
            for (k, (file, origin)) in model.mechanism.links[self.links[i]]
                .meshes
                .iter()
                .enumerate()
            {
                let entity = self.path(&match k {
                    0 => format!("{path}/mesh"),
                    k => format!("{path}/mesh{k}"),
                });
                let [r, g, b] = COLOURS[i];
                log(
                    entity.clone(),
                    &rerun::Asset3D::from_file_contents(
                        model.mesh_bytes(file)?,
                        Some(rerun::MediaType::obj()),
                    )
                    .with_albedo_factor(
                        rerun::datatypes::Rgba32::from_unmultiplied_rgba(r, g, b, alpha),
                    ),
                )?;
                log(entity, &transform(origin))?;
            }
        }
        let t = &model.params.turbine;
        log(
            self.path("world/turbine"),
            &rerun::Cylinders3D::from_lengths_and_radii(
                [(t.top_z_m - t.bottom_z_m) as f32],
                [t.radius_m as f32],
            )
            .with_centers([[
                model.turbine_axis_m()[0] as f32,
                model.turbine_axis_m()[1] as f32,
                ((t.bottom_z_m + t.top_z_m) / 2.0) as f32,
            ]])
            .with_colors([rerun::Color::from_rgb(230, 230, 235)]),
        )?;
        log(
            self.path(LUFF_CYLINDER),
            &rerun::LineStrips3D::update_fields()
                .with_radii([0.12])
                .with_colors([rerun::Color::from_rgb(200, 60, 40)]),
        )?;
        log(
            self.path("world/tip_trail"),
            &rerun::LineStrips3D::update_fields()
                .with_radii([0.03])
                .with_colors([rerun::Color::from_rgb(60, 160, 230)]),
        )?;
        log(
            self.path("world/setpoint"),
            &rerun::Points3D::update_fields()
                .with_radii([0.15])
                .with_colors([rerun::Color::from_rgb(250, 200, 30)]),
        )?;
        log(
            self.path("world/contact_force"),
            &rerun::Arrows3D::update_fields()
                .with_radii([0.05])
                .with_colors([rerun::Color::from_rgb(220, 30, 200)]),
        )?;
        Ok(())
    }

    /// Buffers a frame if one is due at the state's time, with the hover setpoint if any.
    pub fn push(&mut self, s: &Outputs, setpoint_w: Option<[f64; 3]>) {
        if s.tick < self.next_tick {
            return;
        }
        self.next_tick += s.ticks(self.period_s);
        let v = &s.vessel;
        let poses = s.mechanism.link_poses(&s.joints.positions);
        let mut frame = [parts(&Isometry3::from_parts(v.position_m.into(), v.attitude)); 5];
        for i in 1..CHAIN.len() {
            frame[i] = parts(&(poses[self.links[i - 1]].inverse() * poses[self.links[i]]));
        }
        self.pending.poses.push(frame);
        self.pending.cylinder.push(
            self.anchors
                .map(|l| v32(&(poses[l] * Point3::origin()).coords)),
        );
        let c = &s.contact;
        self.pending
            .contact
            .push((v32(&c.point_m), v32(&(c.force_n * ARROW_M_PER_N))));
        self.pending
            .setpoints
            .push(setpoint_w.map(|p| p.map(|v| v as f32)));
        self.pending.times_s.push(s.time_s);
        if s.tick >= self.next_trail_tick {
            self.next_trail_tick += s.ticks(TRAIL_PERIOD_S);
            self.trail.push_back(v32(&s.tip.position_m));
            while self.trail.len() as f64 > TRAIL_S / TRAIL_PERIOD_S {
                self.trail.pop_front();
            }
            self.pending
                .trails
                .push(self.trail.iter().copied().collect());
            self.pending.trail_times_s.push(s.time_s);
        }
    }

    /// The frames buffered so far; the buffer starts again, empty.
    pub fn take(&mut self) -> SceneBatch {
        let empty = SceneBatch::empty(self.pending.root.clone());
        std::mem::replace(&mut self.pending, empty)
    }
}

/// Frames taken from [`SceneColumns`], to be sent (on any thread).
#[derive(Default)]
pub struct SceneBatch {
    root: String,
    times_s: Vec<f64>,
    /// Per frame and chain entry: translation, quaternion.
    poses: Vec<[([f32; 3], [f32; 4]); 5]>,
    cylinder: Vec<[[f32; 3]; 2]>,
    contact: Vec<([f32; 3], [f32; 3])>,
    /// The hover setpoint per frame (none outside AMC).
    setpoints: Vec<Option<[f32; 3]>>,
    trail_times_s: Vec<f64>,
    trails: Vec<Vec<[f32; 3]>>,
}

impl SceneBatch {
    fn empty(root: String) -> SceneBatch {
        SceneBatch {
            root,
            ..SceneBatch::default()
        }
    }

    fn path(&self, p: &str) -> String {
        format!("{}{p}", self.root)
    }

    /// Sends the frames, one column chunk per entity.
    pub fn send(self, rec: &RecordingStream) -> Result<()> {
        if self.times_s.is_empty() {
            return Ok(());
        }
        let time = TimeColumn::new_duration_secs(TIMELINE, self.times_s.iter().copied());
        for (i, (_, path)) in CHAIN.iter().enumerate() {
            let columns = rerun::Transform3D::update_fields()
                .with_many_translation(self.poses.iter().map(|f| f[i].0))
                .with_many_quaternion(
                    self.poses
                        .iter()
                        .map(|f| rerun::Quaternion::from_xyzw(f[i].1)),
                )
                .columns_of_unit_batches()
                .map_err(rerun_error)?;
            send_in_order(rec, self.path(path), time.clone(), columns)?;
        }
        let columns = rerun::LineStrips3D::new(self.cylinder.iter().copied())
            .columns_of_unit_batches()
            .map_err(rerun_error)?;
        send_in_order(rec, self.path(LUFF_CYLINDER), time.clone(), columns)?;
        let columns = rerun::Arrows3D::from_vectors(self.contact.iter().map(|c| c.1))
            .with_origins(self.contact.iter().map(|c| c.0))
            .columns_of_unit_batches()
            .map_err(rerun_error)?;
        send_in_order(rec, self.path("world/contact_force"), time.clone(), columns)?;
        if self.setpoints.iter().any(Option::is_some) {
            let columns = rerun::Points3D::new(self.setpoints.iter().flatten().copied())
                .columns(self.setpoints.iter().map(|p| usize::from(p.is_some())))
                .map_err(rerun_error)?;
            send_in_order(rec, self.path("world/setpoint"), time, columns)?;
        }
        if !self.trails.is_empty() {
            let time = TimeColumn::new_duration_secs(TIMELINE, self.trail_times_s.iter().copied());
            let path = self.path("world/tip_trail");
            let columns = rerun::LineStrips3D::new(self.trails)
                .columns_of_unit_batches()
                .map_err(rerun_error)?;
            send_in_order(rec, path, time, columns)?;
        }
        Ok(())
    }
}
