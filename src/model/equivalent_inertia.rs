//! The spec's hand-written equivalent inertias (appendix C.4, eq. 2.42-2.47), kept as the
//! spec wrote them so that they can be cross-checked against the multibody mass matrix.
//!
//! What the hand model does, and so what the cross-check shows:
//! - Luff: J = Iyy_boom + m_boom·x_boom² + Iyy_tel + m_tel·(x_tel + d)², levers along the
//!   boom from the pivot (eq. 2.45); it drops the centres' offsets normal to the boom.
//!   Appendix C.4 omits the telescope's centre; we read it as the telescope origin plus its
//!   centre (Table 3.2 plus Table 3.1: 0.2 + 10.852 m).
//! - Slew: Izz_king + (Izz_boom + Izz_tel)·cos²θ + (Ixx_boom + Ixx_tel)·sin²θ +
//!   (m_boom·x_boom² + m_tel·(x_tel + d)²)·cos²θ. C.4 writes cos θ and sin θ on the
//!   principal inertias; a principal inertia tilted by θ projects with cos² and sin²,
//!   which is what we use. It drops the king's centre offset and the pivot's offset L2.
//! - Luff cylinder: M_eq = J (a² + b² − 2ab cos α)/(ab sin α)², eq. 2.44.
//! - Telescope: its mass, and the winch's equivalent inertia m r² (eq. 2.47).

use serde::Serialize;

use crate::base::error::Result;
use crate::model::joints::JointPositions;
use crate::model::luff_geometry::LuffGeometry;
use crate::model::mechanism::Mechanism;

/// One body's data as the hand model uses it (Table 3.1, 3.2).
#[derive(Debug, Clone, Copy)]
pub struct HandBody {
    pub mass_kg: f64,
    /// Lever of the centre along the boom from the luff pivot (x in the boom frame), in m.
    pub lever_m: f64,
    /// Principal inertias Ixx, Iyy, Izz at the centre, in kg·m².
    pub principal_kgm2: [f64; 3],
}

/// The hand model's inputs.
#[derive(Debug, Clone, Copy)]
pub struct HandModel {
    pub king: HandBody,
    pub boom: HandBody,
    /// Telescope, with its lever at zero extension.
    pub telescope: HandBody,
}

/// The equivalent inertias at one pose.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct EquivalentInertias {
    /// Inertia of king, boom and telescope about the slew axis, in kg·m².
    pub slew_inertia_kgm2: f64,
    /// Inertia of boom and telescope about the luff pivot, in kg·m².
    pub luff_inertia_kgm2: f64,
    /// Mass that the luff inertia puts on the cylinder (eq. 2.44), in kg.
    pub luff_cylinder_mass_kg: f64,
    /// Mass moved by the telescope winch, in kg.
    pub telescope_mass_kg: f64,
    /// The telescope mass seen at the winch drum (eq. 2.47), in kg·m².
    pub telescope_winch_inertia_kgm2: f64,
}

impl HandModel {
    /// Reads the bodies from the URDF: links `king`, `boom`, `telescope`.
    pub fn from_mechanism(mech: &Mechanism) -> Result<HandModel> {
        let body = |name: &str, lever_offset_m: f64| -> Result<HandBody> {
            let link = &mech.links[mech.link_index(name)?];
            let i = link.inertia_kgm2;
            Ok(HandBody {
                mass_kg: link.mass_kg,
                lever_m: lever_offset_m + link.com_m.x,
                principal_kgm2: [i[(0, 0)], i[(1, 1)], i[(2, 2)]],
            })
        };
        let telescope_origin_m = mech.joints[mech.actuated[2]].origin.translation.x;
        Ok(HandModel {
            king: body("king", 0.0)?,
            boom: body("boom", 0.0)?,
            telescope: body("telescope", telescope_origin_m)?,
        })
    }

    /// The equivalent inertias at pose `q`; `drum_radius_m` is the telescope winch's.
    pub fn at(
        &self,
        q: &JointPositions,
        luff: &LuffGeometry,
        drum_radius_m: f64,
    ) -> EquivalentInertias {
        let (b, t, k) = (&self.boom, &self.telescope, &self.king);
        let tel_lever = t.lever_m + q.telescope_extension_m;
        let luff_inertia = b.principal_kgm2[1]
            + b.mass_kg * b.lever_m.powi(2)
            + t.principal_kgm2[1]
            + t.mass_kg * tel_lever.powi(2);
        let (s, c) = q.luff_angle_rad.sin_cos();
        let slew_inertia = k.principal_kgm2[2]
            + (b.principal_kgm2[2] + t.principal_kgm2[2]) * c * c
            + (b.principal_kgm2[0] + t.principal_kgm2[0]) * s * s
            + (b.mass_kg * b.lever_m.powi(2) + t.mass_kg * tel_lever.powi(2)) * c * c;
        EquivalentInertias {
            slew_inertia_kgm2: slew_inertia,
            luff_inertia_kgm2: luff_inertia,
            luff_cylinder_mass_kg: luff.equivalent_mass(luff_inertia, q.luff_angle_rad),
            telescope_mass_kg: t.mass_kg,
            telescope_winch_inertia_kgm2: t.mass_kg * drum_radius_m.powi(2),
        }
    }
}
