//! The three FMUs one library makes, told apart by the GUID the importer passes.

/// Which FMU an instance is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// The plant alone: valves in, sensors out.
    Plant,
    /// The twin's PLC alone: sensors in, valves out.
    Controller,
    /// Both: the operator's panel in, everything out.
    Twin,
}

impl Kind {
    pub const ALL: [Kind; 3] = [Kind::Plant, Kind::Controller, Kind::Twin];

    /// The FMU's file name.
    pub fn file_name(self) -> &'static str {
        match self {
            Kind::Plant => "gangway-plant.fmu",
            Kind::Controller => "gangway-controller.fmu",
            Kind::Twin => "gangway.fmu",
        }
    }

    /// The model identifier: the shared library's name inside the FMU.
    pub fn model_identifier(self) -> &'static str {
        match self {
            Kind::Plant => "gangway_plant",
            Kind::Controller => "gangway_controller",
            Kind::Twin => "gangway",
        }
    }

    pub fn model_name(self) -> &'static str {
        match self {
            Kind::Plant => "gangway-plant",
            Kind::Controller => "gangway-controller",
            Kind::Twin => "gangway",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            Kind::Plant => {
                "The gangway's plant (mechanics, hydraulics, contact, vessel motion): valve \
                 efforts and brakes in, the sensor frame out"
            }
            Kind::Controller => {
                "The gangway twin's PLC (hover, bumper force control, pressure feedback, \
                 supervision): the sensor frame and the operator's panel in, the command frame out"
            }
            Kind::Twin => {
                "The whole gangway twin, plant and PLC: the operator's panel in, everything out"
            }
        }
    }

    /// Each FMU's own GUID (libcosim keys its unpacked FMUs by GUID, so no two may share
    /// one), changing with the crate's version.
    pub fn guid(self) -> String {
        format!(
            "gangway-{}-{}",
            self.model_name(),
            env!("CARGO_PKG_VERSION")
        )
    }

    /// The kind whose GUID this is.
    pub fn from_guid(guid: &str) -> Option<Kind> {
        Kind::ALL.into_iter().find(|k| k.guid() == guid)
    }
}
