//! The gangway model: the mechanism (`gangway.urdf`) and its parameters (`gangway.toml`),
//! loaded together and checked against each other, and its control system (`control.toml`).
//! A model folder holds all three; [`Model::from_sources`] takes the embedded control file.

pub mod equivalent_inertia;
pub mod hull;
pub mod joint_space_dynamics;
pub mod joints;
pub mod kinematics;
pub mod layout;
pub mod luff_geometry;
pub mod mechanism;

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

use crate::base::error::{Error, Result};
use crate::model::joints::JointPositions;
use crate::model::kinematics::DhChain;
use crate::model::layout::Layout;
use crate::model::luff_geometry::LuffGeometry;
use crate::model::mechanism::Mechanism;
use crate::params::{ControlParams, Params};

/// The default model, compiled in so the binary runs from anywhere.
pub const EMBEDDED_URDF: &str = include_str!("../../model/gangway.urdf");
pub const EMBEDDED_PARAMS: &str = include_str!("../../model/gangway.toml");
pub const EMBEDDED_CONTROL: &str = include_str!("../../model/control.toml");
const CONTROL_EMBEDDED_NAME: &str = "model/control.toml (embedded)";

/// The default meshes, compiled in beside the default model.
const EMBEDDED_MESHES: &[(&str, &[u8])] = &[
    (
        "meshes/vessel.obj",
        include_bytes!("../../model/meshes/vessel.obj"),
    ),
    (
        "meshes/tower.obj",
        include_bytes!("../../model/meshes/tower.obj"),
    ),
    (
        "meshes/king.obj",
        include_bytes!("../../model/meshes/king.obj"),
    ),
    (
        "meshes/boom.obj",
        include_bytes!("../../model/meshes/boom.obj"),
    ),
    (
        "meshes/telescope.obj",
        include_bytes!("../../model/meshes/telescope.obj"),
    ),
];

/// URDF link names the gangway relies on.
pub const TIP_LINK: &str = "tip";
pub const KING_ANCHOR_LINK: &str = "luff_cylinder_king_anchor";
pub const BOOM_ANCHOR_LINK: &str = "luff_cylinder_boom_anchor";

/// How far the URDF may disagree with the TOML lengths before loading fails, in m.
const CONSISTENCY_TOLERANCE_M: f64 = 1e-6;

/// The URDF's fixed joint a layout places: the tower's foot on the vessel.
pub const MOUNT_JOINT: &str = "mount";

/// Mechanism and parameters, placed by a layout.
#[derive(Debug, Clone)]
pub struct Model {
    pub mechanism: Mechanism,
    pub params: Params,
    /// Where the tower and the turbine stand ([`Model::with_layout`]; the spec's by default).
    pub layout: Layout,
    /// The layout's working pose ([`layout`]), within the joints' limits.
    pub working_pose: JointPositions,
    /// Folder the URDF's relative mesh paths resolve against (None when embedded).
    pub dir: Option<PathBuf>,
    /// The parameter file as read, for errors found after loading.
    pub params_file: String,
    /// The control system (`control.toml`).
    pub control: ControlParams,
    /// The control file as read, for errors found after loading.
    pub control_file: String,
    /// The two parameter documents' text, for overlays ([`Model::with_params`]).
    params_text: String,
    control_text: String,
}

impl Model {
    /// The model compiled into the binary (`model/` at build time).
    pub fn embedded() -> Result<Model> {
        Self::from_sources(
            "model/gangway.urdf (embedded)",
            EMBEDDED_URDF,
            "model/gangway.toml (embedded)",
            EMBEDDED_PARAMS,
            None,
        )
    }

    /// `DIR/gangway.urdf` and `DIR/gangway.toml`.
    pub fn load_dir(dir: &Path) -> Result<Model> {
        let read = |name: &str| -> Result<(String, String)> {
            let path = dir.join(name);
            let shown = path.display().to_string();
            let text = std::fs::read_to_string(&path).map_err(|source| Error::Io {
                file: shown.clone(),
                source,
            })?;
            Ok((shown, text))
        };
        let (urdf_file, urdf) = read("gangway.urdf")?;
        let (params_file, params) = read("gangway.toml")?;
        let (control_file, control) = read("control.toml")?;
        let mut model = Self::from_sources(
            &urdf_file,
            &urdf,
            &params_file,
            &params,
            Some(dir.to_path_buf()),
        )?;
        model.control = ControlParams::from_toml(&control_file, &control)?;
        model.control_file = control_file;
        model.control_text = control;
        Ok(model)
    }

    /// Parses both documents and checks that they agree.
    pub fn from_sources(
        urdf_file: &str,
        urdf: &str,
        params_file: &str,
        params: &str,
        dir: Option<PathBuf>,
    ) -> Result<Model> {
        let mechanism = Mechanism::from_urdf(urdf_file, urdf)?;
        let text = params;
        let params = Params::from_toml(params_file, params)?;
        Self::check_params(&params, params_file)?;
        let model = Model {
            mechanism,
            params,
            layout: Layout::spec(),
            working_pose: JointPositions::default(),
            dir,
            params_file: params_file.to_string(),
            control: ControlParams::from_toml(CONTROL_EMBEDDED_NAME, EMBEDDED_CONTROL)?,
            control_file: CONTROL_EMBEDDED_NAME.to_string(),
            params_text: text.to_string(),
            control_text: EMBEDDED_CONTROL.to_string(),
        };
        model.check_consistency(params_file)?;
        let layout = model.layout.clone();
        model.with_layout(&layout)
    }

    /// This model placed by `layout`: the tower's foot (the URDF's joint "mount") where the
    /// layout stands it, the turbine where it stands, and the working pose, checked: the tower
    /// on the deck, the turbine clear of the hull, the working pose within the joints' limits.
    /// Each refusal is one error naming the layout's file, the field and the clearance.
    pub fn with_layout(&self, layout: &Layout) -> Result<Model> {
        let mut model = Model {
            layout: layout.clone(),
            ..self.clone()
        };
        let file = &layout.file;
        if let Some(tower) = layout.tower {
            let m = &mut model.mechanism;
            let mount = m
                .joints
                .iter()
                .position(|j| j.name == MOUNT_JOINT)
                .ok_or_else(|| Error::Urdf {
                    file: m.file.clone(),
                    message: format!(
                        "has no joint {MOUNT_JOINT:?}, which {file} places (its [tower])"
                    ),
                })?;
            m.joints[mount].origin = Isometry3::from_parts(
                Translation3::from(tower.position_m),
                UnitQuaternion::from_axis_angle(&Vector3::z_axis(), tower.parked_heading_rad),
            );
            if let Some(hull) = &layout.hull {
                let d = hull
                    .form
                    .signed_distance_m(tower.position_m.x, tower.position_m.y);
                if d >= 0.0 {
                    return Err(Error::invalid(
                        file,
                        "tower.position_m",
                        format!(
                            "[{}, {}, {}]",
                            tower.position_m.x, tower.position_m.y, tower.position_m.z
                        ),
                        format!(
                            "the tower stands {d:.2} m off the deck of hull {} ({})",
                            hull.name, hull.file
                        ),
                    ));
                }
            }
        }
        let turbine = &model.params.turbine;
        let [ax, ay] = layout.turbine_axis_m();
        if let Some(hull) = &layout.hull {
            let clearance = hull.form.signed_distance_m(ax, ay) - turbine.radius_m;
            if clearance <= 0.0 {
                return Err(Error::invalid(
                    file,
                    "turbine.distance_m",
                    layout.turbine_distance_m,
                    format!(
                        "the turbine (radius {} m, its axis at x = {ax:.2} m, y = {ay:.2} m) reaches {:.2} m into hull {} (clearance {clearance:.2} m; the hull {}, the radius {})",
                        turbine.radius_m,
                        -clearance,
                        hull.name,
                        hull.file,
                        model.params_file
                    ),
                ));
            }
        }
        // The working pose is the gangway's as much as the layout's: its joints' limits and
        // lengths (the URDF), the turbine's and the bumper's radii (gangway.toml), the heights
        // (the hull's waterline).
        let sources = format!(
            "the gangway of {} and {}{}",
            model.mechanism.file,
            model.params_file,
            layout.hull.as_ref().map_or(String::new(), |h| format!(
                ", on hull {} ({})",
                h.name, h.file
            ))
        );
        model.working_pose = model.reach_working_pose().map_err(|e| match e {
            Error::Invalid {
                file,
                field,
                value,
                reason,
            } => Error::Invalid {
                file,
                field,
                value,
                reason: format!("{reason} ({sources})"),
            },
            e => e,
        })?;
        Ok(model)
    }

    /// The layout's working pose: the gangway slewed to face the turbine's axis, the tip at
    /// the landing's height with its bumper `start_clearance_m` from the turbine's surface
    /// (eq. 2.19-2.24), rounded to 1e-9 rad and m (a pose an operator sets).
    fn reach_working_pose(&self) -> Result<JointPositions> {
        let layout = &self.layout;
        let m = &self.mechanism;
        let poses = m.link_poses(&JointPositions::default());
        let mounting = m.joint_frame(m.actuated[0], &poses);
        let king = mounting.translation.vector;
        let [ax, ay] = layout.turbine_axis_m();
        let (dx, dy) = (ax - king.x, ay - king.y);
        let to_axis = (dx * dx + dy * dy).sqrt();
        let gap = self.params.turbine.radius_m
            + self.params.contact.tip_radius_m
            + layout.start_clearance_m;
        let file = &layout.file;
        if to_axis <= gap {
            return Err(Error::invalid(
                file,
                "turbine.distance_m",
                layout.turbine_distance_m,
                format!(
                    "the turbine's axis is {to_axis:.2} m from the slew axis: the working pose's tip would be inside the turbine"
                ),
            ));
        }
        let reach = to_axis - gap;
        let target = Point3::new(
            king.x + dx / to_axis * reach,
            king.y + dy / to_axis * reach,
            layout.landing_z_m(),
        );
        let p = mounting.inverse() * target;
        let q = self.dh().inverse(&p.coords).map_err(|e| {
            Error::invalid(
                file,
                "landing.height_m",
                layout.landing_height_m,
                e.to_string(),
            )
        })?;
        let round = |x: f64| (x * 1e9).round() / 1e9;
        let q = JointPositions::new(
            round(q.slew_angle_rad),
            round(q.luff_angle_rad),
            round(q.telescope_extension_m),
        );
        let fields = [
            (
                "turbine.bearing_deg",
                layout.turbine_bearing_rad.to_degrees(),
                "deg",
                180.0 / std::f64::consts::PI,
            ),
            (
                "landing.height_m",
                layout.landing_height_m,
                "deg",
                180.0 / std::f64::consts::PI,
            ),
            ("turbine.distance_m", layout.turbine_distance_m, "m", 1.0),
        ];
        for (k, (field, value, unit, per_si)) in fields.into_iter().enumerate() {
            let j = m.actuated_joint(k);
            let v = q.as_vector()[k];
            let beyond = (j.lower - v).max(v - j.upper);
            if beyond > 0.0 {
                return Err(Error::invalid(
                    file,
                    field,
                    value,
                    format!(
                        "the working pose needs the {} joint at {:.3} {unit}, {:.3} {unit} beyond its limits [{:.3}, {:.3}] {unit}",
                        j.name,
                        v * per_si,
                        beyond * per_si,
                        j.lower * per_si,
                        j.upper * per_si
                    ),
                ));
            }
        }
        Ok(q)
    }

    /// The turbine's axis in the world frame, x and y, in m (the layout's).
    pub fn turbine_axis_m(&self) -> [f64; 2] {
        self.layout.turbine_axis_m()
    }

    /// The text of `gangway.toml` as read.
    pub fn params_text(&self) -> &str {
        &self.params_text
    }

    /// The text of `control.toml` as read.
    pub fn control_text(&self) -> &str {
        &self.control_text
    }

    /// This mechanism with other parameters (an overlay of the files), checked as the files
    /// are: each table's ranges, then the URDF's agreement with the lengths.
    pub fn with_params(&self, params: Params, control: ControlParams) -> Result<Model> {
        params.validate(&self.params_file)?;
        Self::check_params(&params, &self.params_file)?;
        control.validate(&self.control_file)?;
        let model = Model {
            params,
            control,
            ..self.clone()
        };
        model.check_consistency(&self.params_file)?;
        let layout = model.layout.clone();
        model.with_layout(&layout)
    }

    /// What the gangway needs of its parameters beyond their ranges.
    fn check_params(params: &Params, params_file: &str) -> Result<()> {
        if params.telescope.drum_radius_m.is_none() {
            return Err(Error::invalid(
                params_file,
                "telescope.drum_radius_m",
                "(missing)",
                "the telescope winch needs a drum radius",
            ));
        }
        if params.telescope.end_stop.is_none() {
            return Err(Error::invalid(
                params_file,
                "telescope.end_stop",
                "(missing)",
                "the telescope needs end stops",
            ));
        }
        if params.slew.drum_radius_m.is_some() || params.slew.end_stop.is_some() {
            return Err(Error::invalid(
                params_file,
                "slew.drum_radius_m / slew.end_stop",
                "(present)",
                "only the telescope has a winch drum and end stops",
            ));
        }
        Ok(())
    }

    /// The bytes of a mesh the URDF names (relative to the model folder).
    pub fn mesh_bytes(&self, filename: &str) -> Result<Vec<u8>> {
        match &self.dir {
            Some(dir) => {
                let path = dir.join(filename);
                std::fs::read(&path).map_err(|source| Error::Io {
                    file: path.display().to_string(),
                    source,
                })
            }
            None => EMBEDDED_MESHES
                .iter()
                .find(|(name, _)| *name == filename)
                .map(|(_, bytes)| bytes.to_vec())
                .ok_or_else(|| Error::Urdf {
                    file: self.mechanism.file.clone(),
                    message: format!("names mesh {filename:?}, which is not compiled in"),
                }),
        }
    }

    pub fn dh(&self) -> DhChain {
        self.params.kinematics.into()
    }

    pub fn luff_geometry(&self) -> LuffGeometry {
        self.params.luff_cylinder_geometry.into()
    }

    /// Position of a link's origin in the gangway frame (DH frame 0) at `q`.
    pub fn point_in_gangway_frame(&self, link: &str, q: &JointPositions) -> Result<Vector3<f64>> {
        let m = &self.mechanism;
        let pose = m.pose_in_gangway_frame(m.link_index(link)?, q);
        Ok((pose * Point3::origin()).coords)
    }

    /// The URDF must place the tip and the luff cylinder anchors where the TOML's
    /// Table 2.1 and 2.3 lengths say.
    fn check_consistency(&self, params_file: &str) -> Result<()> {
        // Each point rides on the body the model takes it for: the tip on the telescope, the
        // luff cylinder's anchors on the king and on the boom.
        let m = &self.mechanism;
        let [slew, luff, telescope] = m.actuated;
        for (link, on, not_on) in [
            (TIP_LINK, telescope, None),
            (KING_ANCHOR_LINK, slew, Some(luff)),
            (BOOM_ANCHOR_LINK, luff, Some(telescope)),
        ] {
            let l = m.link_index(link)?;
            let moved =
                m.joint_moves_link(on, l) && not_on.is_none_or(|j| !m.joint_moves_link(j, l));
            if !moved {
                return Err(Error::Urdf {
                    file: m.file.clone(),
                    message: format!(
                        "link {link:?} must move with joint {:?}{}",
                        m.joints[on].name,
                        not_on.map_or(String::new(), |j| format!(
                            " and not with joint {:?}",
                            m.joints[j].name
                        ))
                    ),
                });
            }
        }
        let dh = self.dh();
        let g = &self.params.luff_cylinder_geometry;
        let home = JointPositions::default();
        let pivot = Vector3::new(dh.l2_m, 0.0, dh.l1_m);
        let expected = [
            (
                TIP_LINK,
                Vector3::new(dh.l2_m + dh.l3_m, 0.0, dh.l1_m + dh.l4_m),
                "kinematics (l2_m + l3_m, 0, l1_m + l4_m)",
            ),
            (
                KING_ANCHOR_LINK,
                pivot + Vector3::new(g.l1_m, 0.0, -g.l2_m),
                "kinematics + luff_cylinder_geometry (l2_m + l1_m, 0, l1_m - l2_m)",
            ),
            (
                BOOM_ANCHOR_LINK,
                pivot + Vector3::new(g.l4_m, 0.0, -g.l3_m),
                "kinematics + luff_cylinder_geometry (l2_m + l4_m, 0, l1_m - l3_m)",
            ),
        ];
        for (link, want, source) in expected {
            let got = self.point_in_gangway_frame(link, &home)?;
            if (got - want).norm() > CONSISTENCY_TOLERANCE_M {
                return Err(Error::invalid(
                    &self.mechanism.file,
                    format!("link {link} (parked, in the gangway frame)"),
                    format!("({:.4}, {:.4}, {:.4}) m", got.x, got.y, got.z),
                    format!(
                        "disagrees with {params_file} {source} = ({:.4}, {:.4}, {:.4}) m",
                        want.x, want.y, want.z
                    ),
                ));
            }
        }
        Ok(())
    }
}
