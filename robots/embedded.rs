// The embedded robots: URDF, position control rate (the paper's Table I)
// and a comfortable, non-singular start posture of each. The one list of
// them, included by the `fdcc` program (rust/fdcc-cli/src/robots.rs) and
// the engine's tests (rust/fdcc/tests/common/mod.rs).

/// `(name, URDF text, control rate in Hz, start posture)`, chain
/// `base_link` to `tcp` with the sensor at `sensor_link`.
type EmbeddedRobot = (&'static str, &'static str, f64, &'static [f64]);

/// Universal Robots UR10 at 125 Hz.
const EMBEDDED_UR10: EmbeddedRobot = (
    "UR10",
    include_str!("ur10.urdf"),
    125.0,
    &[0.3, -1.2, 1.5, -1.9, -1.57, 0.2],
);
/// Schunk LWA4P at 100 Hz.
const EMBEDDED_LWA4P: EmbeddedRobot = (
    "LWA4P",
    include_str!("lwa4p.urdf"),
    100.0,
    &[0.2, 0.6, 1.4, 0.1, 1.0, 0.1],
);
/// KUKA KR16 at 83.3 Hz.
const EMBEDDED_KR16: EmbeddedRobot = (
    "KR16",
    include_str!("kr16.urdf"),
    83.3,
    &[0.2, 0.3, -0.3, 0.1, 0.8, 0.1],
);
/// A generic seven-joint arm (`tests/urdf/arm7.urdf`) at 125 Hz.
const EMBEDDED_ARM7: EmbeddedRobot = (
    "7-joint arm",
    include_str!("../tests/urdf/arm7.urdf"),
    125.0,
    &[0.3, 0.5, 0.2, -1.2, 0.3, 0.8, 0.1],
);
