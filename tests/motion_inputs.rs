//! The vessel's motion set from outside (an FMU's inputs): against motion whose every
//! derivative is known.

use gangway::sim::motion_inputs::MotionInputs;

#[test]
fn constant_acceleration_is_recovered_exactly_and_the_pose_follows_its_rates() {
    // x = x0 + v0 t + a t²/2 on every degree of freedom, sent every 10 ms as position and
    // rate: the backward difference of the rates is a, exactly (to rounding), from the
    // second setting on; between settings the pose advances by the rate it was sent with.
    let (x0, v0, a) = (0.3, -0.2, 0.7);
    let h = 0.01;
    let mut m = MotionInputs::at_rest(0.0, [0.0; 6]);
    for k in 0..100 {
        let t = k as f64 * h;
        let x = x0 + v0 * t + 0.5 * a * t * t;
        let v = v0 + a * t;
        m.set(t, [x; 6], [v; 6]);
        let now = m.sample(t);
        assert_eq!(now.value, [x; 6]);
        assert_eq!(now.rate, [v; 6]);
        let expected_a = if k == 0 { 0.0 } else { a };
        for acc in now.acceleration {
            assert!((acc - expected_a).abs() < 1e-9, "k {k}: {acc}");
        }
        let mid = m.sample(t + h / 2.0);
        for p in mid.value {
            assert!((p - (x + v * h / 2.0)).abs() < 1e-15, "k {k}: {p}");
        }
    }
}

#[test]
fn before_any_setting_the_vessel_rests_where_it_was_put() {
    let pose = [0.0, 0.0, 0.5, 0.02, -0.01, 0.0];
    let m = MotionInputs::at_rest(0.0, pose);
    let s = m.sample(3.0);
    assert_eq!(s.value, pose);
    assert_eq!(s.rate, [0.0; 6]);
    assert_eq!(s.acceleration, [0.0; 6]);
}
