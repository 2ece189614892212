//! The known path nearest a name that is none (a typo, the C struct's field
//! name written in a YAML file, a group left out), for the "did you mean"
//! of every reader: the ROS adapters (through `fdcc_param_nearest`), the
//! `fdcc` program and Python.

use super::{adapter_keys, table};

/// The path of the table's row, its alias or field, or the adapter key
/// nearest `name` by edit distance, if one is near enough to be what was
/// meant (at most a third of the name's length, and at least 2, edits;
/// none for names shorter than 4). A
/// field name (`max_cartesian_velocity`) stands for its first row
/// (`limits/linear_velocity`); a path's last part (`linear_velocity`) for
/// the path, one edit further. Not real-time safe (it allocates).
pub fn nearest(name: &str) -> Option<&'static str> {
    let rows = table::rows().flat_map(|r| {
        std::iter::once((r.path, r.path, 0))
            .chain(r.aliases.iter().map(move |a| (*a, r.path, 0)))
            .chain(std::iter::once((r.field, first_of(r.field), 0)))
    });
    let keys = adapter_keys::keys().map(|k| (k.path, k.path, 0));
    let tails = table::rows()
        .map(|r| r.path)
        .chain(adapter_keys::keys().map(|k| k.path))
        .filter_map(|p| p.rsplit_once('/').map(|(_, tail)| (tail, p, 1)));
    // A name of a few letters is too short to guess from.
    let limit = if name.len() < 4 {
        0
    } else {
        (name.len() / 3).max(2)
    };
    rows.chain(keys)
        .chain(tails)
        .map(|(candidate, path, extra)| (distance(name, candidate) + extra, path))
        .filter(|(d, path)| *d <= limit && *path != name)
        .min_by_key(|(d, _)| *d)
        .map(|(_, path)| path)
}

/// The path of a field's first row.
fn first_of(field: &str) -> &'static str {
    table::of_field(field, None).map_or("", |r| r.path)
}

/// Levenshtein distance of two ASCII-ish strings (bytes).
fn distance(a: &str, b: &str) -> usize {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitution = diagonal + usize::from(ca != cb);
            diagonal = row[j + 1];
            row[j + 1] = substitution.min(row[j] + 1).min(row[j + 1] + 1);
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_struct_field_a_typo_and_a_missing_group_find_their_path() {
        assert_eq!(
            nearest("max_cartesian_velocity"),
            Some("limits/linear_velocity")
        );
        assert_eq!(nearest("max_spring_wrench"), Some("limits/spring_force"));
        assert_eq!(nearest("workspace_enabled"), Some("workspace/enabled"));
        assert_eq!(nearest("nullspace_stiffness"), Some("nullspace/stiffness"));
        assert_eq!(nearest("stifness/trans_x"), Some("stiffness/trans_x"));
        assert_eq!(nearest("linear_velocity"), Some("limits/linear_velocity"));
        assert_eq!(nearest("ft_sensor_timout"), Some("ft_sensor_timeout"));
        assert_eq!(nearest("publish_rat"), Some("publish_rate"));
    }

    #[test]
    fn nothing_near_is_no_suggestion() {
        assert_eq!(nearest("banana_split_sundae"), None);
        assert_eq!(nearest("x"), None);
        // A known path is not its own suggestion.
        assert_ne!(nearest("publish_rate"), Some("publish_rate"));
    }

    #[test]
    fn the_distance_is_levenshteins() {
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(distance("", "abc"), 3);
        assert_eq!(distance("same", "same"), 0);
    }
}
