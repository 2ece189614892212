//! The keys a framework adapter reads itself, beside the engine's table:
//! the links and joints that name the chain, the topics, the sensor's
//! timing, the nodelet's cycle. They have no [`Params`](super::Params)
//! field (the engine never sees them), but they are rows of one schema
//! with the table: path, kind, unit, range, default, doc, and the scope
//! (which adapter and which controller mode reads them). The ROS 1
//! controllers and nodelet read them through the C ABI
//! (`fdcc_adapter_key_*`), the `fdcc` program and docs/parameters.md from
//! here, so that a key is written down once.
//!
//! None of them is live: they are read when the controller starts.

use std::ffi::CStr;

use super::table::c;

/// What a key's value is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyKind {
    /// A number in the range.
    Number,
    /// true or false.
    Flag,
    /// A string (a link, a topic, a handle).
    Text,
    /// A list of strings.
    TextList,
    /// A list of numbers.
    NumberList,
    /// One of [`AdapterKey::choices`].
    Choice,
}

/// Which adapters and which controller modes read a key: a union of the
/// constants below, one adapter bit and one mode bit at least.
pub mod scope {
    /// The ros_control controllers.
    pub const CONTROLLER: u32 = 1;
    /// The nodelet (a cell without ros_control).
    pub const NODELET: u32 = 2;
    /// The motion controller (no sensor).
    pub const MOTION: u32 = 4;
    /// The compliance controller.
    pub const COMPLIANCE: u32 = 8;
    /// The force controller (no spring).
    pub const FORCE: u32 = 16;
    /// Both adapters.
    pub const ADAPTERS: u32 = CONTROLLER | NODELET;
    /// Every mode.
    pub const MODES: u32 = MOTION | COMPLIANCE | FORCE;
    /// The modes that read a force-torque sensor.
    pub const SENSING: u32 = COMPLIANCE | FORCE;
}

/// What a key holds when it is not given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KeyDefault {
    /// It must be given.
    Required,
    /// Another value stands in, as the doc says (`compliance_ref_link`:
    /// `end_effector_link`'s).
    Derived,
    /// This number.
    Number(f64),
    /// This flag.
    Flag(bool),
    /// This text (or choice).
    Text(&'static str),
}

/// One key.
#[derive(Clone, Copy, Debug)]
pub struct AdapterKey {
    /// Path below the controller's namespace, e.g. `tcp_offset/x`.
    pub path: &'static str,
    /// Its kind.
    pub kind: KeyKind,
    /// Unit of a number (or of a list's numbers); empty otherwise.
    pub unit: &'static str,
    /// The closed range of a number (of each number of a list); a value
    /// must also be finite.
    pub min: f64,
    /// Its upper end.
    pub max: f64,
    /// The lower end itself is not allowed (`> 0`).
    pub min_excluded: bool,
    /// The value when it is not given.
    pub default: KeyDefault,
    /// The words a choice takes.
    pub choices: &'static [&'static str],
    /// Who reads it ([`scope`]).
    pub scope: u32,
    /// One line of documentation.
    pub doc: &'static str,
    /// `path`, NUL-terminated, for the C ABI.
    pub c_path: &'static CStr,
    /// `unit`, NUL-terminated.
    pub c_unit: &'static CStr,
    /// `doc`, NUL-terminated.
    pub c_doc: &'static CStr,
    /// A text default, NUL-terminated.
    pub c_default_text: Option<&'static CStr>,
    /// `choices`, NUL-terminated.
    pub c_choices: &'static [&'static CStr],
}

impl AdapterKey {
    /// Whether `adapter` (a [`scope`] adapter bit) reads this key in `mode`
    /// (a mode bit).
    pub fn applies(&self, adapter: u32, mode: u32) -> bool {
        self.scope & adapter != 0 && self.scope & mode != 0
    }

    /// Whether `value` (a number, a flag as 0 or 1, or one element of a
    /// number list) is finite and in this key's range; else what it must
    /// be. Not for texts and choices.
    pub fn check_number(&self, value: f64) -> Result<(), String> {
        match self.kind {
            KeyKind::Flag if value == 0.0 || value == 1.0 => Ok(()),
            KeyKind::Flag => Err("must be true or false".to_owned()),
            // No key takes an infinity (none means "off" by it).
            _ if !value.is_finite() => Err("must be finite".to_owned()),
            _ if (value > self.min || (value == self.min && !self.min_excluded))
                && value <= self.max =>
            {
                Ok(())
            }
            _ => Err(format!("must be in {}", self.range())),
        }
    }

    /// Whether `word` is one of a choice's words; else which they are.
    pub fn check_choice(&self, word: &str) -> Result<(), String> {
        if self.choices.contains(&word) {
            Ok(())
        } else {
            Err(format!(
                "'{word}' is not one of {}",
                self.choices.join(", ")
            ))
        }
    }

    /// The range of a number as an interval with its unit:
    /// `(0, 10000] Hz`, `(-inf, inf) m`.
    pub fn range(&self) -> String {
        let end = |x: f64| {
            if x.is_infinite() {
                if x > 0.0 { "inf" } else { "-inf" }.to_owned()
            } else {
                format!("{x}")
            }
        };
        // An infinite end is open: no key takes an infinity.
        let open = if self.min_excluded || self.min.is_infinite() {
            '('
        } else {
            '['
        };
        let close = if self.max.is_infinite() { ')' } else { ']' };
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        format!("{open}{}, {}{close}{unit}", end(self.min), end(self.max))
    }
}

/// Every key, in the order of docs/parameters.md.
pub fn keys() -> impl Iterator<Item = &'static AdapterKey> {
    KEYS.iter()
}

/// The number of keys.
pub fn count() -> usize {
    KEYS.len()
}

/// Key `index` of [`keys`], if there is one.
pub fn at(index: usize) -> Option<&'static AdapterKey> {
    KEYS.get(index)
}

/// The key at `path`, if any.
pub fn find(path: &str) -> Option<&'static AdapterKey> {
    KEYS.iter().find(|k| k.path == path)
}

const INF: f64 = f64::INFINITY;

macro_rules! key {
    (@make $path:literal, $kind:ident, $unit:literal, $min:expr, $max:expr, $excl:expr,
     $default:expr, $text:expr, [$($choice:literal),*], $scope:expr, $doc:literal) => {
        AdapterKey {
            path: $path,
            kind: KeyKind::$kind,
            unit: $unit,
            min: $min,
            max: $max,
            min_excluded: $excl,
            default: $default,
            choices: &[$($choice),*],
            scope: $scope,
            doc: $doc,
            c_path: c(concat!($path, "\0")),
            c_unit: c(concat!($unit, "\0")),
            c_doc: c(concat!($doc, "\0")),
            c_default_text: $text,
            c_choices: &[$(c(concat!($choice, "\0"))),*],
        }
    };
    (text $path:literal, required, $scope:expr, $doc:literal) => {
        key!(@make $path, Text, "", 0.0, 0.0, false, KeyDefault::Required, None, [], $scope, $doc)
    };
    (text $path:literal, derived, $scope:expr, $doc:literal) => {
        key!(@make $path, Text, "", 0.0, 0.0, false, KeyDefault::Derived, None, [], $scope, $doc)
    };
    (text $path:literal, $default:literal, $scope:expr, $doc:literal) => {
        key!(@make $path, Text, "", 0.0, 0.0, false, KeyDefault::Text($default),
             Some(c(concat!($default, "\0"))), [], $scope, $doc)
    };
    (choice $path:literal, [$first:literal $(, $choice:literal)*], $scope:expr, $doc:literal) => {
        key!(@make $path, Choice, "", 0.0, 0.0, false, KeyDefault::Text($first),
             Some(c(concat!($first, "\0"))), [$first $(, $choice)*], $scope, $doc)
    };
    (flag $path:literal, $default:literal, $scope:expr, $doc:literal) => {
        key!(@make $path, Flag, "", 0.0, 1.0, false, KeyDefault::Flag($default), None, [], $scope, $doc)
    };
    (rate $path:literal, $default:expr, $scope:expr, $doc:literal) => {
        key!(@make $path, Number, "Hz", 0.0, 10000.0, true, $default, None, [], $scope, $doc)
    };
    (timeout $path:literal, $default:expr, $scope:expr, $doc:literal) => {
        key!(@make $path, Number, "s", 0.0, INF, true, KeyDefault::Number($default), None, [], $scope, $doc)
    };
    (number $path:literal, $unit:literal, $default:expr, $doc:literal) => {
        key!(@make $path, Number, $unit, -INF, INF, false, KeyDefault::Number($default), None, [],
             scope::ADAPTERS | scope::MODES, $doc)
    };
}

use scope::{ADAPTERS, COMPLIANCE, CONTROLLER, MODES, MOTION, NODELET, SENSING};

static KEYS: &[AdapterKey] = &[
    key!(text "type", derived, CONTROLLER | MODES,
         "The controller's plugin, read by controller_manager (fdcc_controllers/CartesianComplianceController, ...)"),
    key!(@make "joints", TextList, "", 0.0, 0.0, false, KeyDefault::Required, None, [], ADAPTERS | MODES,
         "The hardware's names of the chain's joints, in the order the commands go out"),
    key!(text "robot_base_link", required, ADAPTERS | MODES,
         "The link the chain starts at; target and current poses are in it"),
    key!(text "end_effector_link", required, ADAPTERS | MODES,
         "The link the chain ends at (with tcp_offset: the tool point's link)"),
    key!(text "compliance_ref_link", derived, ADAPTERS | MODES,
         "The frame stiffness, damping and the target wrench act in (default: end_effector_link)"),
    key!(text "ft_sensor_ref_link", derived, ADAPTERS | SENSING,
         "The frame the sensor's readings are in (default: the sensor handle's frame, else end_effector_link)"),
    key!(text "ft_sensor_handle", "", CONTROLLER | SENSING,
         "A ros_control force-torque sensor handle to read in the control cycle (empty: the ft_sensor_wrench topic)"),
    key!(timeout "ft_sensor_timeout", 0.1, ADAPTERS | SENSING,
         "Time without a new reading (or with only NaN ones) before the sensor counts as lost and the controller holds (> 0)"),
    key!(@make "ft_sensor_freeze_timeout", Number, "s", 0.0, INF, false, KeyDefault::Number(0.0), None, [],
         ADAPTERS | SENSING,
         "A reading that repeats bit for bit this long is a dead driver's last value: the sensor counts as lost (0: never)"),
    key!(flag "ft_sensor_averaging", true, ADAPTERS | SENSING,
         "Each update takes the mean of the topic's readings since the last one, not only the newest"),
    key!(text "target_frame_topic", "target_frame", ADAPTERS | MODES,
         "The topic of the target pose (geometry_msgs/PoseStamped)"),
    key!(rate "publish_rate", KeyDefault::Number(100.0), ADAPTERS | MODES,
         "Rate of current_pose and current_twist (> 0)"),
    key!(flag "solver/publish_state_feedback", false, ADAPTERS | MODES,
         "FZI's; no effect (current_pose and current_twist are always published), accepted so FZI files load"),
    key!(@make "nullspace/posture", NumberList, "rad or m", -INF, INF, false, KeyDefault::Derived, None, [],
         ADAPTERS | MODES,
         "The posture spring's joint positions, in the order of joints (default: the posture at start)"),
    key!(number "tcp_offset/x", "m", 0.0, "The tool point in end_effector_link: position"),
    key!(number "tcp_offset/y", "m", 0.0, "The tool point in end_effector_link: position"),
    key!(number "tcp_offset/z", "m", 0.0, "The tool point in end_effector_link: position"),
    key!(number "tcp_offset/qx", "", 0.0, "The tool point in end_effector_link: orientation, a unit quaternion"),
    key!(number "tcp_offset/qy", "", 0.0, "The tool point in end_effector_link: orientation, a unit quaternion"),
    key!(number "tcp_offset/qz", "", 0.0, "The tool point in end_effector_link: orientation, a unit quaternion"),
    key!(number "tcp_offset/qw", "", 1.0, "The tool point in end_effector_link: orientation, a unit quaternion"),
    key!(@make "tool_identification/angle", Number, "rad", 0.0, 1.2, true, KeyDefault::Number(0.5), None, [],
         ADAPTERS | COMPLIANCE,
         "identify_tool: how far each orientation is tilted from the start (about horizontal axes)"),
    key!(@make "tool_identification/speed", Number, "rad/s", 0.0, 1.0, true, KeyDefault::Number(0.2), None, [],
         ADAPTERS | COMPLIANCE,
         "identify_tool: how fast the target orientation turns (the caps still hold)"),
    key!(@make "tool_identification/poses", Number, "", 4.0, 24.0, false, KeyDefault::Number(7.0), None, [],
         ADAPTERS | COMPLIANCE,
         "identify_tool: orientations measured at rest, the start among them (a whole number)"),
    key!(@make "trajectory/hold_back_distance", Number, "m", 0.0, 1.0, false, KeyDefault::Number(0.05), None, [],
         ADAPTERS | MOTION | COMPLIANCE,
         "follow_joint_trajectory: the trajectory's time slows once the virtual tool is half this far from the trajectory's point and stops at this distance (0: it never waits)"),
    key!(@make "trajectory/goal_time", Number, "s", 0.0, 600.0, false, KeyDefault::Number(1.0), None, [],
         ADAPTERS | MOTION | COMPLIANCE,
         "follow_joint_trajectory: how long after the trajectory's end the joints may take to come within the goal tolerance, where the goal gives no goal_time_tolerance"),
    key!(flag "ignore_unknown_parameters", false, ADAPTERS | MODES,
         "An unknown key in the namespace is a warning, not an error (for a namespace shared with other tools)"),
    key!(choice "mode", ["compliance", "motion", "force"], NODELET | MODES,
         "Which controller the nodelet is"),
    key!(choice "command_type", ["trajectory", "array"], NODELET | MODES,
         "The commands' message: trajectory_msgs/JointTrajectory or std_msgs/Float64MultiArray"),
    key!(text "command_topic", "command", NODELET | MODES,
         "The topic the joint commands go out on"),
    key!(choice "cycle", ["timer", "joint_states"], NODELET | MODES,
         "What starts a control cycle: a timer at control_rate, or each joint_states message"),
    key!(rate "control_rate", KeyDefault::Derived, NODELET | MODES,
         "The timer's rate with cycle timer (> 0; default: publish_rate)"),
    key!(timeout "joint_states_timeout", 0.5, NODELET | MODES,
         "Time without joint_states before the nodelet stops commanding (> 0)"),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::table;

    #[test]
    fn every_key_is_read_by_an_adapter_in_a_mode_and_is_no_table_row() {
        for k in keys() {
            assert!(k.scope & scope::ADAPTERS != 0, "{}", k.path);
            assert!(k.scope & scope::MODES != 0, "{}", k.path);
            assert!(
                table::find(k.path).is_none(),
                "{} is a table row too",
                k.path
            );
            assert_eq!(find(k.path).map(|f| f.path), Some(k.path));
            assert_eq!(k.c_path.to_str(), Ok(k.path));
            assert_eq!(
                k.kind == KeyKind::Choice,
                !k.choices.is_empty(),
                "{}",
                k.path
            );
            if let KeyDefault::Text(t) = k.default {
                assert_eq!(
                    k.c_default_text.map(|c| c.to_str()),
                    Some(Ok(t)),
                    "{}",
                    k.path
                );
                if k.kind == KeyKind::Choice {
                    assert!(k.check_choice(t).is_ok(), "{}", k.path);
                }
            }
            if let KeyDefault::Number(x) = k.default {
                assert!(k.check_number(x).is_ok(), "{}: its default {x}", k.path);
            }
        }
        let mut paths: Vec<_> = keys().map(|k| k.path).collect();
        paths.sort_unstable();
        paths.dedup();
        assert_eq!(paths.len(), count());
    }

    #[test]
    fn numbers_are_checked_against_their_range() {
        let rate = find("publish_rate").unwrap();
        assert!(rate.check_number(100.0).is_ok());
        assert!(rate.check_number(10000.0).is_ok());
        assert_eq!(
            rate.check_number(0.0).unwrap_err(),
            "must be in (0, 10000] Hz"
        );
        assert!(rate.check_number(10000.5).is_err());
        assert!(rate.check_number(f64::NAN).is_err());
        assert!(rate.check_number(f64::INFINITY).is_err());
        let timeout = find("ft_sensor_timeout").unwrap();
        assert!(timeout.check_number(1e-6).is_ok());
        assert!(timeout.check_number(-1.0).is_err());
        let x = find("tcp_offset/x").unwrap();
        assert!(x.check_number(-3.0).is_ok());
        assert!(x.check_number(f64::NAN).is_err());
        assert!(
            find("ft_sensor_averaging")
                .unwrap()
                .check_number(0.5)
                .is_err()
        );
    }

    #[test]
    fn choices_name_their_words() {
        let mode = find("mode").unwrap();
        assert!(mode.check_choice("force").is_ok());
        assert_eq!(
            mode.check_choice("gentle").unwrap_err(),
            "'gentle' is not one of compliance, motion, force"
        );
    }

    #[test]
    fn scopes_say_who_reads_a_key() {
        let handle = find("ft_sensor_handle").unwrap();
        assert!(handle.applies(scope::CONTROLLER, scope::FORCE));
        assert!(!handle.applies(scope::CONTROLLER, scope::MOTION));
        assert!(!handle.applies(scope::NODELET, scope::COMPLIANCE));
        let cycle = find("cycle").unwrap();
        assert!(cycle.applies(scope::NODELET, scope::MOTION));
        assert!(!cycle.applies(scope::CONTROLLER, scope::MOTION));
        // A key nobody reads has no row.
        assert!(find("ft_sensor_wrench_topic").is_none());
    }
}
