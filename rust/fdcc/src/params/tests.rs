//! The parameters' defaults and validation.

use super::Params;

#[test]
fn defaults_are_valid_and_the_papers() {
    let p = Params::default();
    assert_eq!(p.validate(), Ok(()));
    assert_eq!(p.end_effector_mass, 1.0);
    assert_eq!(p.stiffness, [500.0, 500.0, 500.0, 30.0, 30.0, 30.0]);
    assert_eq!(p.damping, [310.0, 310.0, 310.0, 75.0, 75.0, 75.0]);
}

#[test]
fn errors_name_the_field() {
    let cases: Vec<(Params, &str)> = vec![
        (
            Params {
                link_mass: 0.0,
                ..Default::default()
            },
            "link_mass",
        ),
        (
            Params {
                end_effector_mass: -1.0,
                ..Default::default()
            },
            "end_effector_mass",
        ),
        (
            Params {
                end_effector_inertia: [0.04, 0.04, 0.04, 0.05, 0.0, 0.0],
                ..Default::default()
            },
            "end_effector_inertia",
        ),
        (
            Params {
                stiffness: [500.0, -1.0, 500.0, 30.0, 30.0, 30.0],
                ..Default::default()
            },
            "stiffness[1]",
        ),
        (
            Params {
                damping: [f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0],
                ..Default::default()
            },
            "damping[0]",
        ),
        (
            Params {
                internal_rate: 0.0,
                ..Default::default()
            },
            "internal_rate",
        ),
    ];
    assert_named(cases);
}

#[test]
fn errors_name_the_field_of_the_loop_and_the_limits() {
    let cases: Vec<(Params, &str)> = vec![
        (
            Params {
                max_period: 10.0,
                ..Default::default()
            },
            "max_period",
        ),
        (
            Params {
                resync_tolerance: 0.0,
                ..Default::default()
            },
            "resync_tolerance",
        ),
        (
            Params {
                joint_limit_tolerance: -0.01,
                ..Default::default()
            },
            "joint_limit_tolerance",
        ),
        (
            Params {
                joint_limit_tolerance: f64::INFINITY,
                ..Default::default()
            },
            "joint_limit_tolerance",
        ),
        (
            Params {
                max_joint_velocity: f64::NAN,
                ..Default::default()
            },
            "max_joint_velocity",
        ),
        (
            Params {
                gravity: [0.0, f64::INFINITY, 0.0],
                ..Default::default()
            },
            "gravity[1]",
        ),
        (
            Params {
                twist_timeout: 0.0,
                ..Default::default()
            },
            "twist_timeout",
        ),
    ];
    assert_named(cases);
}

#[test]
fn errors_name_the_field_of_the_limits() {
    let cases: Vec<(Params, &str)> = vec![
        (
            Params {
                nullspace_stiffness: -1.0,
                ..Default::default()
            },
            "nullspace_stiffness",
        ),
        (
            Params {
                max_cartesian_velocity: [0.25, f64::NAN],
                ..Default::default()
            },
            "max_cartesian_velocity[1]",
        ),
        (
            Params {
                max_spring_wrench: [-5.0, 1.0],
                ..Default::default()
            },
            "max_spring_wrench[0]",
        ),
        (
            Params {
                workspace_min: [0.0, f64::NEG_INFINITY, 0.0],
                ..Default::default()
            },
            "workspace_min[1]",
        ),
        (
            Params {
                workspace_min: [0.0, 0.0, 0.5],
                workspace_max: [1.0, 1.0, 0.5],
                ..Default::default()
            },
            "workspace_max[2]",
        ),
    ];
    assert_named(cases);
}

fn assert_named(cases: Vec<(Params, &str)>) {
    for (p, field) in cases {
        let msg = p.validate().expect_err(field).to_string();
        assert!(
            msg.contains(&format!("`{field}`")) || msg.contains(field),
            "{msg} should name {field}"
        );
    }
}

mod table {
    use crate::params::table::{at, count, find, of_field, rows};
    use crate::{Error, ParamKind, Params};
    use std::collections::BTreeSet;

    #[test]
    fn every_path_is_unique_and_every_field_has_a_row() {
        let mut paths = BTreeSet::new();
        for r in rows() {
            for p in std::iter::once(r.path).chain(r.aliases.iter().copied()) {
                assert!(paths.insert(p), "{p} twice");
            }
            assert_eq!(r.c_path.to_str(), Ok(r.path));
            assert_eq!(r.c_unit.to_str(), Ok(r.unit));
            assert!(!r.doc.is_empty() && r.min <= r.max, "{}", r.path);
            assert!(std::ptr::eq(find(r.path).expect("found"), r));
        }
        assert_eq!(count(), rows().count());
        assert!(at(count()).is_none() && at(0).is_some());
        // Every field of Params but the tool point (fixed at creation) is
        // in the table: the Debug form names them all.
        let debug = format!("{:?}", Params::default());
        let fields: Vec<&str> = debug
            .split([',', '{'])
            .filter_map(|f| f.split(':').next())
            .map(|f| f.trim().trim_start_matches("Params").trim())
            .take_while(|f| *f != "tcp_offset")
            .filter(|f| !f.is_empty() && f.chars().all(|c| c.is_ascii_lowercase() || c == '_'))
            .collect();
        assert!(fields.len() > 25, "{fields:?}");
        for field in fields {
            assert!(rows().any(|r| r.field == field), "no row for {field}");
        }
    }

    #[test]
    fn rows_get_and_set_their_field() {
        for r in rows() {
            let mut p = Params::default();
            assert_eq!(p.get(r.path), Ok(r.default_value()));
            // A valid value other than the default: within the range.
            let v = r.example_value();
            p.set(r.path, v).expect(r.path);
            assert_eq!(p.get(r.path), Ok(v), "{}", r.path);
            // Only this row changed.
            let moved: Vec<&str> = crate::params::table::non_default(&p)
                .map(|o| o.path)
                .collect();
            assert_eq!(moved, [r.path]);
        }
        let mut p = Params::default();
        p.set("nullspace/damping", 0.5).expect("an alias");
        assert_eq!(p.nullspace_damping, 0.5);
        assert_eq!(
            p.set("stiffness/trans_w", 1.0),
            Err(Error::UnknownParameter)
        );
        assert_eq!(p.get("stiffness"), Err(Error::UnknownParameter));
        assert!(p.set("workspace/enabled", 0.5).is_err());
        assert!(p.set("solver/iterations", 2.5).is_err());
        assert!(p.set("damping/rot_z", f64::NAN).is_err());
        assert!(p.set("max_period", 2.0).is_err());
        assert_eq!(
            p,
            Params {
                nullspace_damping: 0.5,
                ..Params::default()
            }
        );
    }

    /// One definition of valid: a value outside a row's range is one that
    /// `validate` rejects (the range's ends are the validation's bounds),
    /// and the rejection names that row's field.
    #[test]
    fn the_ranges_are_the_validations() {
        for r in rows().filter(|r| r.kind == ParamKind::Number) {
            let mut outside = Vec::new();
            if r.min.is_finite() {
                outside.push(r.min - 1e-9 * r.min.abs().max(1.0));
            }
            if r.max.is_finite() {
                outside.push(r.max + 1e-9 * r.max.abs().max(1.0));
            }
            for v in outside {
                let mut p = Params::default();
                p.set(r.path, v).expect_err(r.path);
                // Past the row's own check, validate rejects it too.
                r.set_unchecked(&mut p, v);
                let e = p.validate().expect_err(r.path);
                // The row, or the field's first one where the error is of
                // the whole field (the inertia tensor's definiteness).
                let named = e.parameter().expect("a row");
                assert_eq!(named.field, r.field, "{e}");
                assert!(named.path == r.path || named.index == Some(0), "{e}");
            }
        }
        let row = |f, i| of_field(f, i).map(|r| r.path);
        assert_eq!(row("workspace_max", Some(2)), Some("workspace/max_z"));
        assert_eq!(
            row("end_effector_inertia", None),
            Some("end_effector/inertia/xx")
        );
        assert_eq!(row("tcp_offset", None), None);
    }
}
