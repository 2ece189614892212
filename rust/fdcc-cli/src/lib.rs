//! The `fdcc` program as a library: the simulated cell, the paper's
//! experiments, plots and reports, and the URDF check. `src/main.rs` is the
//! command line over it; the tests call it directly.
#![forbid(unsafe_code)]

pub mod cell;
pub mod check;
pub mod config;
pub mod experiments;
pub mod fzi;
pub mod identify;
pub mod migrate;
pub mod params_doc;
pub mod plot;
pub mod report;
pub mod robots;
pub mod run;
pub mod self_motion;
pub mod servo;
pub mod sim;
pub mod stability;
pub mod tune;
