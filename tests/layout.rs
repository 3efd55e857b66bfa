//! Layouts: where the tower and the turbine stand, the working pose they give, and the
//! layouts that are refused (model/layouts/, src/model/layout.rs).

mod common;

use std::process::Command;

use gangway::model::layout::Layout;
use gangway::model::TIP_LINK;
use gangway::JointPositions;

/// The tip's world position at `q` (the vessel at its mean pose), from the URDF's chain.
fn tip_in_world(model: &gangway::Model, q: &JointPositions) -> nalgebra::Vector3<f64> {
    let m = &model.mechanism;
    let poses = m.link_poses(q);
    poses[m.link_index(TIP_LINK).unwrap()].translation.vector
}

/// The spec's layout is the spec's geometry: the URDF's mount, the turbine 36 m ahead, and
/// the working pose the templates started from before layouts (slew 0, luff 0, telescope
/// 36 − 3 − 0.3 − 1.2 − (10 + L2 + L3) = 1.5 m, by hand).
#[test]
fn the_spec_layout_is_the_spec_geometry() {
    let model = common::model();
    assert_eq!(model.layout.name, "spec");
    assert!(model.layout.hull.is_none());
    assert_eq!(model.turbine_axis_m(), [36.0, 0.0]);
    let q = model.working_pose;
    assert_eq!(
        (q.slew_angle_rad, q.luff_angle_rad, q.telescope_extension_m),
        (0.0, 0.0, 1.5)
    );
}

/// The walk-to-work layout: its working pose puts the tip at the landing's height above the
/// waterline, its bumper the start clearance from the turbine's surface on the line to the axis, slewed
/// out to starboard (−90°: the tower and the turbine's axis both at x = 0), within every
/// joint's limits, and the turbine clear of the hull.
#[test]
fn the_walk_to_work_working_pose_reaches_the_landing() {
    let base = common::model();
    let layout = Layout::load("walk-to-work").unwrap();
    let model = base.with_layout(&layout).unwrap();
    let hull = layout.hull.as_ref().unwrap();
    let q = model.working_pose;
    common::assert_abs("slew", q.slew_angle_rad.to_degrees(), -90.0, 1e-6, "deg");
    let tip = tip_in_world(&model, &q);
    common::assert_abs(
        "tip height above the waterline",
        tip.z + hull.form.cog_above_waterline_m(),
        layout.landing_height_m,
        1e-6,
        "m",
    );
    let [ax, ay] = model.turbine_axis_m();
    let to_axis = ((tip.x - ax).powi(2) + (tip.y - ay).powi(2)).sqrt();
    let p = &model.params;
    common::assert_abs(
        "bumper's gap to the turbine",
        to_axis - p.turbine.radius_m - p.contact.tip_radius_m,
        layout.start_clearance_m,
        1e-6,
        "m",
    );
    for k in 0..3 {
        let j = model.mechanism.actuated_joint(k);
        let v = q.as_vector()[k];
        assert!(v > j.lower && v < j.upper, "{} at {v}", j.name);
    }
    // Mid-stroke after the AMC template's 0.7 m approach; the manual's luff −1.1°.
    common::assert_abs("telescope", q.telescope_extension_m + 0.7, 5.0, 0.05, "m");
    common::assert_abs("luff", q.luff_angle_rad.to_degrees(), -1.1, 0.05, "deg");
    // The ship's side is 10 m from the centre line; the turbine's surface 24.1 m beyond it.
    let water = hull.form.signed_distance_m(ax, ay) - p.turbine.radius_m;
    common::assert_abs(
        "water between the side and the turbine",
        water,
        -ay - 0.5 * hull.form.beam_m - p.turbine.radius_m,
        1e-9,
        "m",
    );
    common::assert_abs("the manual's 24.1 m of water", water, 24.1, 1e-9, "m");
    // The tower's foot is the model's mount: the king stands at the layout's x, y.
    let poses = model.mechanism.link_poses(&JointPositions::default());
    let king = model
        .mechanism
        .joint_frame(model.mechanism.actuated[0], &poses);
    let t = layout.tower.unwrap().position_m;
    assert_eq!((king.translation.x, king.translation.y), (t.x, t.y));
}

/// The hull's outline: the deck's edge is where the half-breadth says, inside negative.
#[test]
fn the_hulls_outline_gives_signed_distances() {
    let hull = gangway::model::hull::Hull::built_in();
    common::assert_abs(
        "amidships, centre",
        hull.form.signed_distance_m(0.0, 0.0),
        -10.0,
        1e-9,
        "m",
    );
    common::assert_abs(
        "2 m off the side",
        hull.form.signed_distance_m(0.0, -12.0),
        2.0,
        1e-9,
        "m",
    );
    common::assert_abs(
        "ahead of the stem",
        hull.form.signed_distance_m(hull.form.bow_x_m + 5.0, 0.0),
        5.0,
        1e-9,
        "m",
    );
    // Half the beam at the fore shoulder, none at the stem (the parabola).
    assert_eq!(hull.form.half_breadth_m(hull.form.fore_shoulder_x_m), 10.0);
    assert_eq!(hull.form.half_breadth_m(hull.form.bow_x_m), 0.0);
}

fn layout_file(name: &str, edit: &dyn Fn(String) -> String) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("gangway-layout-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}.toml"));
    let text = edit(
        std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("model/layouts/walk-to-work.toml"),
        )
        .unwrap(),
    );
    std::fs::write(&path, text).unwrap();
    path
}

/// Each refused layout is one error line naming the file, the field and the clearance
/// (or the joint's excess), before anything runs: `gangway operability --layout FILE`.
#[test]
fn a_layout_the_vessel_or_the_gangway_cannot_have_is_one_error_line() {
    let cases: [(&str, &str, &str, &str); 4] = [
        // The turbine's axis 8 m abeam: its 3 m radius reaches 5 m into the 10 m half-beam.
        ("inside", "distance_m = 37.1", "distance_m = 8.0", "turbine.distance_m = 8: the turbine (radius 3 m, its axis at x = 0.00 m, y = -8.00 m) reaches 5.00 m into hull sov88 (clearance -5.00 m; the hull model/vessel/sov88.toml (embedded), the radius model/gangway.toml (embedded))"),
        ("off-deck", "position_m = [0.0, -6.5, 2.35]", "position_m = [0.0, -11.0, 2.35]", "tower.position_m = [0, -11, 2.35]: the tower stands 1.00 m off the deck of hull sov88 (model/vessel/sov88.toml (embedded))"),
        ("far", "distance_m = 37.1", "distance_m = 60.0", "turbine.distance_m = 60: the working pose needs the telescope joint at"),
        ("high", "height_m = 25.0", "height_m = 40.0", "landing.height_m = 40: the working pose needs the luff joint at"),
    ];
    for (name, from, to, expected) in cases {
        let path = layout_file(name, &|t: String| {
            assert!(t.contains(from), "{from}");
            t.replace(from, to)
        });
        let out = Command::new(env!("CARGO_BIN_EXE_gangway"))
            .args(["operability", "--layout", path.to_str().unwrap(), "--out"])
            .arg(std::env::temp_dir().join(format!("gangway-layout-out-{}", std::process::id())))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{name}: accepted");
        assert_eq!(err.trim().lines().count(), 1, "{name}: {err}");
        assert!(
            err.contains(&format!("{}: {expected}", path.display())),
            "{name}: {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// A hull file that cannot be a hull is one line naming the file, the field and the value:
/// a length out of range or not a number, stations out of order, a deck under the
/// waterline, an unknown field.
#[test]
fn a_hull_that_cannot_float_is_one_line_naming_its_field() {
    use gangway::model::hull::{Hull, BUILT_IN};
    for (from, to, says) in [
        (
            "beam_m = 20.0",
            "beam_m = 0.0",
            "beam_m = 0: must be within [0.001, 10000]",
        ),
        (
            "draft_m = 6.0",
            "draft_m = nan",
            "draft_m = NaN: must be within",
        ),
        (
            "bow_x_m = 46.55",
            "bow_x_m = 5.0",
            "fore_shoulder_x_m = 10.55: must be smaller than bow_x_m = 5",
        ),
        (
            "depth_m = 9.0",
            "depth_m = 5.0",
            "draft_m = 6: must be smaller than depth_m = 5",
        ),
        ("kg_m = 6.65", "kg_m = 6.65\nkb_m = 3.0", "kb_m"),
    ] {
        let text = BUILT_IN.replacen(from, to, 1);
        assert_ne!(text, BUILT_IN, "{from}");
        let e = Hull::parse("my-hull.toml", &text).unwrap_err().to_string();
        assert!(
            e.starts_with("my-hull.toml") && e.contains(says) && e.lines().count() == 1,
            "{from} → {to}: {e}"
        );
    }
}
