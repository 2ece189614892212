//! `fdcc identify-tool samples.csv`: the engine's tool identification on
//! readings recorded at rest (docs/tool-identification.md), printed as the
//! `tool:` YAML of a controller.

use fdcc::ToolEstimate;

/// A samples file's orientations (`x y z w`) and readings.
pub type Samples = (Vec<[f64; 4]>, Vec<[f64; 6]>);

/// The rows of a samples file: `qx qy qz qw fx fy fz tx ty tz` (the sensor
/// frame's orientation in the base, its untared reading), comma or space
/// separated; blank lines and `#` comments are skipped, and a first line
/// that is not numbers is a header.
pub fn parse_samples(text: &str) -> Result<Samples, String> {
    let mut orientations = Vec::new();
    let mut wrenches = Vec::new();
    let mut first = true;
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|f| !f.is_empty())
            .collect();
        let numbers: Result<Vec<f64>, _> = fields.iter().map(|f| f.parse::<f64>()).collect();
        let Ok(v) = numbers else {
            if first {
                first = false;
                continue; // the header
            }
            return Err(format!("line {}: not numbers: {line}", i + 1));
        };
        first = false;
        if v.len() != 10 {
            return Err(format!(
                "line {}: {} values; a row is qx qy qz qw fx fy fz tx ty tz (10)",
                i + 1,
                v.len()
            ));
        }
        orientations.push([v[0], v[1], v[2], v[3]]);
        wrenches.push([v[4], v[5], v[6], v[7], v[8], v[9]]);
    }
    Ok((orientations, wrenches))
}

/// The estimate as a controller's `tool:` YAML with the `gravity:` it was
/// fitted for (the two belong together), and what else the fit found as
/// comments.
pub fn to_yaml(e: &ToolEstimate, gravity: [f64; 3], samples: usize, source: &str) -> String {
    let [gx, gy, gz] = gravity;
    let [x, y, z] = e.com;
    let [fx, fy, fz] = e.force_bias;
    let [tx, ty, tz] = e.torque_bias;
    format!(
        "# fdcc identify-tool {source}: {samples} orientations, condition {:.1}\n\
         # fit residuals (RMS): {:.3} N, {:.4} N m\n\
         # the sensor's offsets (a tare at rest removes them): force [{fx:.3}, {fy:.3}, {fz:.3}] N, \
         torque [{tx:.4}, {ty:.4}, {tz:.4}] N m\n\
         gravity: {{x: {gx}, y: {gy}, z: {gz}}}\n\
         tool: {{mass: {:.4}, com_x: {x:.4}, com_y: {y:.4}, com_z: {z:.4}}}\n",
        e.condition, e.residual_force, e.residual_torque, e.mass
    )
}
