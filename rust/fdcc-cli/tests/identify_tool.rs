//! `fdcc identify-tool samples.csv`: readings synthesised from a known
//! tool at tilted orientations (closed form: its weight and the weight's
//! moment about the sensor's origin, in sensor axes, plus offsets) give a
//! `tool:` YAML that the controllers' reader takes, with the tool's values.
#![allow(clippy::unwrap_used)]

use fdcc_cli::config;
use nalgebra::{UnitQuaternion, Vector3};

fn csv(rows: &[(UnitQuaternion<f64>, [f64; 6])]) -> String {
    let mut s = String::from("# recorded at rest\nqx,qy,qz,qw,fx,fy,fz,tx,ty,tz\n");
    for (q, w) in rows {
        let v = [q.i, q.j, q.k, q.w, w[0], w[1], w[2], w[3], w[4], w[5]];
        s += &v.map(|x| format!("{x:.12}")).join(",");
        s += "\n";
    }
    s
}

fn run(text: &str, extra: &[&str]) -> std::process::Output {
    let dir = std::env::temp_dir().join(format!("fdcc-identify-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let path = dir.join(format!("samples-{k}.csv"));
    std::fs::write(&path, text).unwrap();
    std::process::Command::new(env!("CARGO_BIN_EXE_fdcc"))
        .arg("identify-tool")
        .arg(&path)
        .args(extra)
        .output()
        .unwrap()
}

#[test]
fn the_printed_tool_yaml_is_the_tool_and_loads_as_a_controllers() {
    let (mass, com) = (0.9, Vector3::new(0.004, 0.011, 0.062));
    let (fb, tb) = (
        Vector3::new(-1.0, 0.5, 2.0),
        Vector3::new(0.03, -0.02, 0.01),
    );
    let g = Vector3::new(0.0, 0.0, -9.81);
    let down = UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0);
    let mut rows = Vec::new();
    for a in [-0.5, 0.0, 0.5] {
        for b in [-0.5, 0.0, 0.5] {
            let r = UnitQuaternion::from_euler_angles(a, b, 0.0) * down;
            let gs = r.inverse() * g;
            let f = gs * mass + fb;
            let t = com.cross(&(gs * mass)) + tb;
            rows.push((r, [f.x, f.y, f.z, t.x, t.y, t.z]));
        }
    }
    let out = run(&csv(&rows), &[]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let yaml = String::from_utf8(out.stdout).unwrap();
    assert!(yaml.contains("9 orientations"), "{yaml}");
    let (p, _) = config::parse(&yaml).unwrap_or_else(|e| panic!("{e}\n{yaml}"));
    assert!((p.tool_mass - mass).abs() < 1e-4, "{yaml}");
    assert_eq!(
        p.gravity,
        [0.0, 0.0, -9.81],
        "the gravity it was fitted for: {yaml}"
    );
    for i in 0..3 {
        assert!((p.tool_com[i] - com[i]).abs() < 1e-4, "{yaml}");
    }
    // Gravity's sign mistaken: a negative mass, refused.
    let out = run(&csv(&rows), &["--gravity", "0,0,9.81"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("negative mass"));
}

#[test]
fn bad_files_are_named_by_line() {
    let out = run("qx,qy\n0,0,0,1,1,2,3\n", &[]);
    assert!(!out.status.success());
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains("line 2: 7 values"), "{e}");
    let out = run("0,0,0,1,0,0,-9,0,0,0\nx,y\n", &[]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("line 2: not numbers"));
    let out = run("0,0,0,1,0,0,-9,0,0,0\n", &["--gravity", "0,-9.81"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("--gravity takes 3 values"));
    let out = run(
        "0,0,0,1,0,0,-9,0,0,0\n0,0,0,1,0,0,-9,0,0,0\n0,0,0,1,0,0,-9,0,0,0\n",
        &[],
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("too alike"));
}
