//! The gangway model: the mechanism (`gangway.urdf`) and its parameters (`gangway.toml`),
//! loaded together and checked against each other, and its control system (`control.toml`).
//! A model folder holds all three; [`Model::from_sources`] takes the embedded control file.

pub mod equivalent_inertia;
pub mod joint_space_dynamics;
pub mod joints;
pub mod kinematics;
pub mod luff_geometry;
pub mod mechanism;

use std::path::{Path, PathBuf};

use nalgebra::{Point3, Vector3};

use crate::base::error::{Error, Result};
use crate::model::joints::JointPositions;
use crate::model::kinematics::DhChain;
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

/// Mechanism and parameters.
#[derive(Debug, Clone)]
pub struct Model {
    pub mechanism: Mechanism,
    pub params: Params,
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
            dir,
            params_file: params_file.to_string(),
            control: ControlParams::from_toml(CONTROL_EMBEDDED_NAME, EMBEDDED_CONTROL)?,
            control_file: CONTROL_EMBEDDED_NAME.to_string(),
            params_text: text.to_string(),
            control_text: EMBEDDED_CONTROL.to_string(),
        };
        model.check_consistency(params_file)?;
        Ok(model)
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
        Ok(model)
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
