//! The HIL layout file and the PLC address: what they accept, and the one line for what
//! they refuse.

use gangway::base::axis::Axis;
use gangway::control::Channel;
use gangway::hil::layout::{Direction, DEFAULT_LAYOUT};
use gangway::hil::{Layout, PlcAddress, Signal};

fn refused(text: &str) -> String {
    Layout::parse(text, "bench.toml").unwrap_err().to_string()
}

#[test]
fn the_shipped_layout_is_the_specs_arrays_and_the_motion_array() {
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
            .find(|(s, _)| *s == g)
            .map(|(_, k)| *k)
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
        let text = DEFAULT_LAYOUT.replacen(from, to, 1);
        assert_ne!(text, DEFAULT_LAYOUT, "{from}");
        let e = refused(&text);
        assert!(
            e.starts_with("bench.toml: ") && e.contains(says),
            "{from} → {to}: {e}"
        );
        assert_eq!(e.lines().count(), 1, "{e}");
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
