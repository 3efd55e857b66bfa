//! The HIL layout file and the PLC address: what they accept, and the one line for what
//! they refuse.

use gangway::base::axis::Axis;
use gangway::control::Channel;
use gangway::hil::layout::{Direction, DEFAULT_LAYOUT};
use gangway::hil::{Layout, PlcAddress, Signal};

fn refused(text: &str) -> String {
    Layout::parse(text, "bench.toml").unwrap_err().to_string()
}

/// `base` with `from` replaced by `to` is refused in one line that names the file and says
/// `says`.
fn refused_as(base: &str, from: &str, to: &str, says: &str) {
    let text = base.replacen(from, to, 1);
    assert_ne!(text, base, "{from}");
    let e = refused(&text);
    assert!(
        e.starts_with("bench.toml: ") && e.contains(says),
        "{from} → {to}: {e}"
    );
    assert_eq!(e.lines().count(), 1, "{e}");
}

#[test]
fn the_twin_layout_is_the_specs_array_names_and_the_motion_array() {
    let l = Layout::default_layout();
    let names: Vec<_> = l
        .symbols
        .iter()
        .map(|s| (s.name.as_str(), s.direction))
        .collect();
    assert_eq!(
        names,
        [
            ("P_Unity.adsOutput", Direction::FromPlc),
            ("P_Unity.adsInput", Direction::ToPlc),
            ("P_Unity.adsMotion", Direction::ToPlc),
        ]
    );
    for s in &l.symbols {
        assert_eq!((s.length, s.bytes()), (16, 64));
        assert_eq!(s.plc_type(), "ARRAY [0..15] OF REAL");
    }
    // Appendix C.3: efforts at 6..8 and the test bit at 15 from the PLC; the luff angle
    // at 5, the contact force at 13 and the echo at 15 to it.
    let slot = |sym: usize, g: Signal| {
        l.symbols[sym]
            .slots
            .iter()
            .find(|s| s.signal == g)
            .map(|s| s.index)
    };
    assert_eq!(slot(0, Signal::Effort(Axis::Slew)), Some(6));
    assert_eq!(slot(0, Signal::Effort(Axis::Telescope)), Some(8));
    assert_eq!(slot(0, Signal::TestBit), Some(15));
    assert_eq!(slot(1, Signal::Measured(Channel::LuffAngleRad)), Some(5));
    assert_eq!(slot(1, Signal::Measured(Channel::BumperForceN)), Some(13));
    assert_eq!(slot(1, Signal::TestEcho), Some(15));
    assert_eq!(slot(2, Signal::Measured(Channel::HeaveM)), Some(2));
}

#[test]
fn a_layout_that_cannot_work_is_one_line_naming_the_file_and_field() {
    for (from, to, says) in [
        (
            "slew_angle_rad = 4",
            "slew_angle_rad = 16",
            "symbol[1].slots.slew_angle_rad = 16: is outside the array [0..15]",
        ),
        (
            "slew_angle_rad = 4",
            "slew_angle_rad = 5",
            "symbol[1].slots = 5: holds two signals",
        ),
        (
            "test_bit = 15 }",
            "test_bit = 15, bumper_force_n = 14 }",
            "symbol[0].slots.bumper_force_n = 14: goes the other way",
        ),
        (
            "slew_effort = 6, ",
            "",
            "symbol.slots = slew_effort: is missing",
        ),
        (
            "heave_m = 2",
            "heave_m = 2\ntest_echo = 15",
            "symbol[2].slots.test_echo = 15: is already in P_Unity.adsInput",
        ),
        (
            "name = \"P_Unity.adsMotion\"",
            "name = \"P_Unity.adsInput\"",
            "symbol[2].name = P_Unity.adsInput: is declared twice",
        ),
        (
            "type = \"REAL\"\nlength = 16\nslots = {",
            "type = \"REAL\"\nlength = 0\nslots = {",
            "symbol[0].length = 0",
        ),
    ] {
        refused_as(DEFAULT_LAYOUT, from, to, says);
    }
    // A misspelt signal, type or field: the file and the line.
    let e = refused(&DEFAULT_LAYOUT.replace("heave_m = 2", "heave = 2"));
    let line = DEFAULT_LAYOUT
        .lines()
        .position(|l| l == "heave_m = 2")
        .unwrap()
        + 1;
    assert!(
        e.starts_with(&format!("bench.toml:{line}:")) && e.contains("heave"),
        "{e}"
    );
    let e = refused(&DEFAULT_LAYOUT.replacen("type = \"REAL\"", "type = \"DINT\"", 1));
    assert!(e.contains("DINT"), "{e}");
    let e = refused(&DEFAULT_LAYOUT.replacen("length = 16", "length = 16\ncount = 1", 1));
    assert!(e.contains("count"), "{e}");
}

#[test]
fn a_plc_address_is_a_net_id_and_optionally_a_host_and_port() {
    let a = PlcAddress::parse("5.80.201.232.1.1", 851, "--plc").unwrap();
    assert_eq!(
        (a.net_id, a.host.as_str(), a.tcp_port),
        ([5, 80, 201, 232, 1, 1], "5.80.201.232", 48898)
    );
    let a = PlcAddress::parse("1.2.3.4.1.1@plc.local", 851, "--plc").unwrap();
    assert_eq!((a.host.as_str(), a.tcp_port), ("plc.local", 48898));
    let a = PlcAddress::parse("1.2.3.4.1.1@127.0.0.1:5000", 852, "--plc").unwrap();
    assert_eq!(
        (a.host.as_str(), a.tcp_port, a.ams_port),
        ("127.0.0.1", 5000, 852)
    );
    assert_eq!(a.label(), "PLC 1.2.3.4.1.1:852 at 127.0.0.1:5000");
    for bad in [
        "",
        "1.2.3.4.1",
        "1.2.3.4.1.1.1",
        "a.2.3.4.1.1",
        "256.2.3.4.1.1",
        "1.2.3.4.1.1@",
        "1.2.3.4.1.1@h:0",
        "1.2.3.4.1.1@h:x",
    ] {
        let e = PlcAddress::parse(bad, 851, "--plc")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with(&format!("--plc = {bad}: ")), "{bad}: {e}");
    }
    let e = PlcAddress::parse("1.2.3.4.1.1", 0, "--plc")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("--ads-port = 0: "), "{e}");
}

/// A layout with a conversion of each kind: the wire's unit, a scale, an offset, a sign,
/// and one signal in two slots.
const CONVERTING: &str = r#"
[[symbol]]
name = "P.out"
direction = "from_plc"
length = 8
[symbol.slots]
slew_effort = 0
luff_effort = { slot = 1, scale = 100.0 }
telescope_effort = { slot = 2, sign = -1, offset = 0.5 }

[[symbol]]
name = "P.in"
direction = "to_plc"
length = 8
[symbol.slots]
luff_angle_rad = { slot = 0, unit = "deg" }
slew_a_pressure_bar = { slot = 1, unit = "MPa" }
bumper_force_n = { slot = 2, unit = "kN", sign = -1 }
joystick_1 = { slot = 3, sign = -1 }
telescope_b_pressure_bar = [4, { slot = 5, unit = "Pa" }]
telescope_extension_m = { slot = 6, scale = 2.0, offset = -1.0 }
"#;

fn wire(bytes: &[u8], k: usize) -> f64 {
    f64::from(f32::from_le_bytes(
        bytes[4 * k..4 * k + 4].try_into().unwrap(),
    ))
}

/// Each conversion kind against a hand value, twin → PLC: 0.5 rad is 28.6479°, 150 bar is
/// 15 MPa, a 4 kN push with sign −1 is −4, the joystick's 0.3 negated is −0.3, 80 bar is 80
/// in one slot and 8e6 Pa in the other, 1.25 m scaled by 2 less 1 is 1.5. PLC → twin, the
/// inverse: 40 on a scale of 100 is 0.4; 0.2 with sign −1 and offset 0.5 is 0.3.
#[test]
fn a_slot_converts_by_its_unit_scale_offset_and_sign_and_back() {
    let l = Layout::parse(CONVERTING, "bench.toml").unwrap();
    let mut f = gangway::control::SensorFrame::default();
    f.encoders.luff = 0.5;
    f.encoders.telescope = 1.25;
    f.pressures_pa.slew[0] = 150e5;
    f.pressures_pa.telescope[1] = 80e5;
    f.bumper_force_n = 4000.0;
    f.operator.joystick[0] = 0.3;
    let mut out = vec![Vec::new()];
    l.encode(&f, 0.0, &mut out);
    let hand = [
        (0, 0.5 * 180.0 / std::f64::consts::PI),
        (1, 15.0),
        (2, -4.0),
        (3, -0.3),
        (4, 80.0),
        (5, 8e6),
        (6, 1.5),
    ];
    for (k, expected) in hand {
        let got = wire(&out[0], k);
        assert!(
            (got - expected).abs() <= 1e-6 * expected.abs(),
            "slot {k}: {got} on the wire, by hand {expected}"
        );
    }
    let mut from_plc = vec![0u8; 32];
    for (k, w) in [(0, 0.25f32), (1, 40.0), (2, 0.2)] {
        from_plc[4 * k..4 * k + 4].copy_from_slice(&w.to_le_bytes());
    }
    let got = l.decode(&[from_plc]).efforts;
    for (axis, expected) in [
        (Axis::Slew, 0.25),
        (Axis::Luff, 0.4),
        (Axis::Telescope, 0.3),
    ] {
        assert!(
            (got[axis] - expected).abs() < 1e-6,
            "{axis:?}: {} from the wire, by hand {expected}",
            got[axis]
        );
    }
}

/// A conversion the signal cannot have is one line naming the field and the value.
#[test]
fn a_conversion_that_cannot_be_is_one_line_naming_the_field() {
    for (from, to, says) in [
        (
            r#"slew_a_pressure_bar = { slot = 1, unit = "MPa" }"#,
            r#"slew_a_pressure_bar = { slot = 1, unit = "deg" }"#,
            r#"symbol[1].slots.slew_a_pressure_bar.unit = "deg": must be one of bar, Pa, kPa, MPa"#,
        ),
        (
            "joystick_1 = { slot = 3, sign = -1 }",
            "joystick_1 = { slot = 3, sign = 2 }",
            "symbol[1].slots.joystick_1.sign = 2: must be 1 or -1",
        ),
        (
            "luff_effort = { slot = 1, scale = 100.0 }",
            "luff_effort = { slot = 1, scale = 0.0 }",
            "symbol[0].slots.luff_effort.scale = 0.0: must be a finite number other than 0",
        ),
        (
            "luff_effort = { slot = 1, scale = 100.0 }",
            "luff_effort = [1, 3]",
            "symbol[0].slots.luff_effort = [1, 3]: comes from the PLC",
        ),
        (
            "joystick_1 = { slot = 3, sign = -1 }",
            "joystick_1 = { slot = 3, gain = -1 }",
            "symbol[1].slots.joystick_1.gain = -1: is not a slot's field",
        ),
        (
            "telescope_b_pressure_bar = [4, { slot = 5, unit = \"Pa\" }]",
            "telescope_b_pressure_bar = [4, { slot = 6, unit = \"Pa\" }]",
            "symbol[1].slots = 6: holds two signals",
        ),
    ] {
        refused_as(CONVERTING, from, to, says);
    }
}

/// The `spec` layout is appendix C.1/C.3/C.4, slot by slot: the PLC's waves in
/// adsOutput[0..5] (m, rad), its efforts in [6..8], its test bit in [15]; to the PLC the
/// joystick with axis 0 negated, the slew and boom angles in degrees, the telescope in m,
/// the pressures in bar with the telescope's B twice and no luffing B, −F_x in [13] and
/// the echo in [15]; nothing else, and no third array.
#[test]
fn the_spec_layout_is_appendix_c_slot_by_slot() {
    let l = Layout::load("spec").unwrap();
    assert_eq!(l.file, "model/hil/spec.toml (embedded)");
    let names: Vec<_> = l.symbols.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["P_Unity.adsOutput", "P_Unity.adsInput"]);
    let table = |sym: usize| -> Vec<(usize, String, String, f64, f64, f64)> {
        l.symbols[sym]
            .slots
            .iter()
            .map(|s| {
                let c = s.conversion;
                (
                    s.index,
                    s.signal.name(),
                    c.unit.to_string(),
                    c.scale,
                    c.offset,
                    c.sign,
                )
            })
            .collect()
    };
    let plain =
        |k: usize, name: &str, unit: &str| (k, name.to_string(), unit.to_string(), 1.0, 0.0, 1.0);
    assert_eq!(
        table(0),
        [
            plain(0, "vessel_surge_m", "m"),
            plain(1, "vessel_sway_m", "m"),
            plain(2, "vessel_heave_m", "m"),
            plain(3, "vessel_roll_rad", "rad"),
            plain(4, "vessel_pitch_rad", "rad"),
            plain(5, "vessel_yaw_rad", "rad"),
            plain(6, "slew_effort", "1"),
            plain(7, "luff_effort", "1"),
            plain(8, "telescope_effort", "1"),
            plain(15, "test_bit", "1"),
        ]
    );
    let mut negated = plain(0, "joystick_1", "1");
    negated.5 = -1.0;
    assert_eq!(
        table(1),
        [
            negated,
            plain(1, "joystick_2", "1"),
            plain(2, "joystick_3", "1"),
            plain(3, "joystick_4", "1"),
            plain(4, "slew_angle_rad", "deg"),
            plain(5, "luff_angle_rad", "deg"),
            plain(6, "telescope_extension_m", "m"),
            plain(7, "slew_a_pressure_bar", "bar"),
            plain(8, "slew_b_pressure_bar", "bar"),
            plain(9, "luff_a_pressure_bar", "bar"),
            plain(10, "telescope_a_pressure_bar", "bar"),
            plain(11, "telescope_b_pressure_bar", "bar"),
            plain(12, "telescope_b_pressure_bar", "bar"),
            plain(13, "bumper_force_n", "N"),
            plain(15, "test_echo", "1"),
        ]
    );
    assert_eq!(l.vessel_slots().as_deref(), Some("P_Unity.adsOutput[0..5]"));
    // The twin's own layout moves the vessel by its sea.
    assert_eq!(Layout::default_layout().vessel_slots(), None);
    // On the wire: 0.1 rad of luff is 5.7296°, a joystick's 0.4 is −0.4, the B pressure
    // in both slots; from the PLC, 0.75 m of heave and 0.02 rad of roll as they are.
    let mut f = gangway::control::SensorFrame::default();
    f.encoders.luff = 0.1;
    f.operator.joystick[0] = 0.4;
    f.pressures_pa.telescope[1] = 42e5;
    f.bumper_force_n = 1234.0;
    let mut out = vec![Vec::new(), Vec::new()];
    l.encode(&f, 1.0, &mut out);
    let to_plc = &out[0];
    for (k, expected) in [
        (5, 0.1 * 180.0 / std::f64::consts::PI),
        (0, -0.4),
        (11, 42.0),
        (12, 42.0),
        (13, 1234.0),
        (15, 1.0),
    ] {
        let got = wire(to_plc, k);
        assert!(
            (got - expected).abs() <= 1e-6 * expected.abs(),
            "slot {k}: {got}, by hand {expected}"
        );
    }
    let mut from_plc = vec![0u8; 64];
    for (k, w) in [(2, 0.75f32), (3, 0.02), (7, -0.5)] {
        from_plc[4 * k..4 * k + 4].copy_from_slice(&w.to_le_bytes());
    }
    let frame = l.decode(&[from_plc]);
    assert_eq!(frame.vessel, [0.0, 0.0, 0.75, f64::from(0.02f32), 0.0, 0.0]);
    assert_eq!(frame.efforts[Axis::Luff], -0.5);
}

/// A layout whose slots move the vessel needs `[vessel_motion]` (how its samples are
/// checked), one without vessel slots must not have it, and its numbers are ranged: each
/// one line naming the field.
#[test]
fn vessel_slots_and_their_vessel_motion_table_come_together() {
    let spec = gangway::hil::layout::EMBEDDED
        .iter()
        .find(|(n, _)| *n == "spec")
        .unwrap()
        .1;
    let table = spec.find("[vessel_motion]").unwrap();
    let e = refused(&spec[..table]);
    assert!(
        e.starts_with("bench.toml: vessel_motion = (none): is missing"),
        "{e}"
    );
    let e = refused(&format!(
        "{DEFAULT_LAYOUT}\n[vessel_motion]\nmax_speed_m_s = 10.0\nmax_rate_rad_s = 1.0\nfit_window_s = 0.2\n"
    ));
    assert!(
        e.contains("vessel_motion = (a table): applies to vessel slots"),
        "{e}"
    );
    for (from, to, says) in [
        (
            "max_speed_m_s = 10.0",
            "max_speed_m_s = 0.0",
            "vessel_motion.max_speed_m_s = 0",
        ),
        (
            "fit_window_s = 0.5",
            "fit_window_s = nan",
            "vessel_motion.fit_window_s = NaN",
        ),
        (
            "max_rate_rad_s = 1.0",
            "max_rate_rad_s = 100.0",
            "vessel_motion.max_rate_rad_s = 100",
        ),
    ] {
        refused_as(spec, from, to, says);
    }
    let e = Layout::load("nosuch").unwrap_err().to_string();
    assert!(
        e.contains("--layout = nosuch") && e.contains("twin, spec"),
        "{e}"
    );
}
