//! `fdcc_model`: a kinematic chain from URDF, with the rigid-body algorithms
//! on the URDF's inertias.

use std::ffi::{CStr, CString, c_char};

use crate::status::{
    FDCC_ERR_INDEX, FDCC_ERR_INVALID_PARAM, FDCC_ERR_NON_FINITE, FDCC_ERR_NULL, FDCC_ERR_SIZE,
    FDCC_ERR_UNKNOWN_LINK, FDCC_ERR_UTF8, FDCC_OK, Failure, RtEngine, fail, fail_engine,
    fdcc_status,
};
use crate::types::{fdcc_params, fdcc_pose, fdcc_wrench};
use crate::{expect_len, ffi_guard, input, non_null, output};

/// An immutable chain built from a URDF (opaque). Safe to share between
/// threads for the read-only calls below.
pub struct fdcc_model {
    pub(crate) model: engine::Model,
    names: Vec<CString>,
}

/// A string argument as UTF-8.
///
/// # Safety
/// `p` must be non-NULL and NUL-terminated.
pub(crate) unsafe fn text<'a>(p: *const c_char, arg: &'static str) -> Result<&'a str, fdcc_status> {
    // SAFETY: the caller's contract.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| fail(FDCC_ERR_UTF8, Failure::NotUtf8(arg)))
}

/// Builds the chain from `base_link` down to `tip_link` of the URDF document
/// `urdf_xml` (the XML text, not a file name). Fixed joints are folded in;
/// revolute, continuous and prismatic joints are supported. On success
/// `*model_out` owns a new model; free it with `fdcc_model_free`.
///
/// Not real-time safe.
///
/// # Safety
/// Strings must be NUL-terminated; `model_out` must be writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_from_urdf(
    urdf_xml: *const c_char,
    base_link: *const c_char,
    tip_link: *const c_char,
    model_out: *mut *mut fdcc_model,
) -> fdcc_status {
    ffi_guard!("fdcc_model_from_urdf", {
        // SAFETY: forwarded contract (no links).
        unsafe { from_urdf(urdf_xml, base_link, tip_link, &[], model_out) }
    })
}

/// As `fdcc_model_from_urdf`, with the chain extended below `tip_link` along
/// fixed joints only (never past a moving joint) to one of the `n_links`
/// links of `links` that hangs there, so that they are all on the chain: a
/// force-torque sensor or a tool frame mounted below the flange. Links
/// elsewhere leave the chain as from `fdcc_model_from_urdf` (check them with
/// `fdcc_model_link_pose`). Not real-time safe.
///
/// # Safety
/// Strings NUL-terminated; `links` readable for `n_links` strings (NULL if
/// `n_links` is 0); `model_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_from_urdf_with_links(
    urdf_xml: *const c_char,
    base_link: *const c_char,
    tip_link: *const c_char,
    links: *const *const c_char,
    n_links: usize,
    model_out: *mut *mut fdcc_model,
) -> fdcc_status {
    ffi_guard!("fdcc_model_from_urdf_with_links", {
        const MAX_LINKS: usize = 16;
        if n_links > MAX_LINKS {
            return fail(
                FDCC_ERR_SIZE,
                Failure::Static("fdcc_model_from_urdf_with_links takes at most 16 links"),
            );
        }
        if n_links > 0 {
            non_null!(links);
        }
        let mut names = [""; MAX_LINKS];
        for (i, name) in names.iter_mut().enumerate().take(n_links) {
            // SAFETY: readable for n_links entries by contract.
            let p = unsafe { *links.add(i) };
            if p.is_null() {
                return fail(FDCC_ERR_NULL, Failure::Null("links[i]"));
            }
            // SAFETY: NUL-terminated by contract.
            match unsafe { text(p, "links[i]") } {
                Ok(t) => *name = t,
                Err(s) => return s,
            }
        }
        // SAFETY: forwarded contract.
        unsafe { from_urdf(urdf_xml, base_link, tip_link, &names[..n_links], model_out) }
    })
}

/// The model of both constructors.
///
/// # Safety
/// As `fdcc_model_from_urdf`.
unsafe fn from_urdf(
    urdf_xml: *const c_char,
    base_link: *const c_char,
    tip_link: *const c_char,
    links: &[&str],
    model_out: *mut *mut fdcc_model,
) -> fdcc_status {
    non_null!(urdf_xml, base_link, tip_link, model_out);
    // SAFETY: checked non-NULL; NUL-terminated by contract.
    let strings = unsafe {
        (
            text(urdf_xml, "urdf_xml"),
            text(base_link, "base_link"),
            text(tip_link, "tip_link"),
        )
    };
    let (xml, base, tip) = match strings {
        (Ok(x), Ok(b), Ok(t)) => (x, b, t),
        (Err(s), _, _) | (_, Err(s), _) | (_, _, Err(s)) => return s,
    };
    let model = match engine::Model::from_urdf_with_links(xml, base, tip, links) {
        Ok(m) => m,
        Err(e) => return fail_engine(e),
    };
    let names = model
        .joints()
        .iter()
        .map(|j| CString::new(j.name.replace('\0', " ")).unwrap_or_default())
        .collect();
    let boxed = Box::new(fdcc_model { model, names });
    // SAFETY: checked non-NULL.
    unsafe { *model_out = Box::into_raw(boxed) };
    FDCC_OK
}

/// Whether the chain links `link_a` and `link_b` are rigidly attached (on
/// one body of the chain: one constant transform between them at every
/// posture): `*attached_out` is 1 or 0. `FDCC_ERR_UNKNOWN_LINK` if one is
/// not on the chain. Not real-time safe.
///
/// # Safety
/// `model` live; strings NUL-terminated; `attached_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_rigidly_attached(
    model: *const fdcc_model,
    link_a: *const c_char,
    link_b: *const c_char,
    attached_out: *mut i32,
) -> fdcc_status {
    ffi_guard!("fdcc_model_rigidly_attached", {
        non_null!(model, link_a, link_b, attached_out);
        // SAFETY: checked non-NULL; NUL-terminated by contract.
        let (a, b) = match unsafe { (text(link_a, "link_a"), text(link_b, "link_b")) } {
            (Ok(a), Ok(b)) => (a, b),
            (Err(s), _) | (_, Err(s)) => return s,
        };
        // SAFETY: checked non-NULL; live by contract.
        let m = unsafe { &(*model).model };
        match m.rigidly_attached(a, b) {
            Some(attached) => {
                // SAFETY: checked non-NULL; writable by contract.
                unsafe { *attached_out = i32::from(attached) };
                FDCC_OK
            }
            None => {
                let name = if m.frame_id(a).is_none() { a } else { b };
                fail_engine(engine::Error::UnknownLink {
                    name: name.to_owned(),
                    role: "link (not on the chain)",
                })
            }
        }
    })
}

/// Frees a model from `fdcc_model_from_urdf`; NULL is a no-op. Controllers
/// made from it keep their own copy. Not real-time safe.
///
/// # Safety
/// `model` must be NULL or a live model, not used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_free(model: *mut fdcc_model) {
    if !model.is_null() {
        // SAFETY: made by Box::into_raw in fdcc_model_from_urdf.
        let _ = std::panic::catch_unwind(|| drop(unsafe { Box::from_raw(model) }));
    }
}

/// Number of moving joints of the chain. Real-time safe.
///
/// # Safety
/// `model` a live model; `dof_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_dof(
    model: *const fdcc_model,
    dof_out: *mut usize,
) -> fdcc_status {
    ffi_guard!("fdcc_model_dof", {
        non_null!(model, dof_out);
        // SAFETY: checked non-NULL.
        unsafe { *dof_out = (*model).model.dof() };
        FDCC_OK
    })
}

/// The limits of joint `index` (chain order from the base) as the URDF
/// gives them: position limits `lower`, `upper` (rad or m; -inf and +inf for
/// a continuous joint), `velocity` (rad/s or m/s) and `acceleration`
/// (rad/s^2 or m/s^2), +inf where the URDF has none. Any output may be NULL.
/// The controller caps velocity and acceleration further by
/// `max_joint_velocity` and `max_joint_acceleration`. Real-time safe.
///
/// # Safety
/// `model` a live model; non-NULL outputs writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_joint_limits(
    model: *const fdcc_model,
    index: usize,
    lower_out: *mut f64,
    upper_out: *mut f64,
    velocity_out: *mut f64,
    acceleration_out: *mut f64,
) -> fdcc_status {
    ffi_guard!("fdcc_model_joint_limits", {
        non_null!(model);
        // SAFETY: checked non-NULL.
        let m = unsafe { &*model };
        let Some(j) = m.model.joints().get(index) else {
            return fail(
                FDCC_ERR_INDEX,
                Failure::Static("joint index is not below the joint count"),
            );
        };
        for (out, value) in [
            (lower_out, j.lower),
            (upper_out, j.upper),
            (velocity_out, j.max_velocity),
            (acceleration_out, j.max_acceleration),
        ] {
            if !out.is_null() {
                // SAFETY: non-NULL, writable by contract.
                unsafe { *out = value };
            }
        }
        FDCC_OK
    })
}

/// Checks joint positions `q` (n, chain order) against the joints' position
/// limits widened by `tolerance` (rad or m, finite, >= 0): `FDCC_OK`, or
/// `FDCC_ERR_MEASUREMENT` with a message naming the first joint outside, its
/// value and its limits. It is the check `fdcc_controller_update`,
/// `_reset` and `_set_state` make with `joint_limit_tolerance`, for callers
/// that want to say which reading was wrong off the real-time thread.
/// Real-time safe.
///
/// # Safety
/// `model` a live model; `q` n readable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_check_positions(
    model: *const fdcc_model,
    q: *const f64,
    n: usize,
    tolerance: f64,
) -> fdcc_status {
    ffi_guard!("fdcc_model_check_positions", {
        non_null!(model, q);
        // SAFETY: checked non-NULL.
        let m = unsafe { &(*model).model };
        expect_len!("n", n, m.dof());
        if !(tolerance.is_finite() && tolerance >= 0.0) {
            return fail(
                FDCC_ERR_INVALID_PARAM,
                Failure::Engine(RtEngine::InvalidParameter {
                    field: "tolerance",
                    index: None,
                    reason: "must be finite and >= 0",
                }),
            );
        }
        // SAFETY: checked non-NULL; n readable by contract.
        let q = unsafe { input(q, n) };
        if q.iter().any(|v| !v.is_finite()) {
            return fail(
                FDCC_ERR_NON_FINITE,
                Failure::Engine(RtEngine::NonFinite("q")),
            );
        }
        match m.check_positions("measured joint positions", q, tolerance) {
            Ok(()) => FDCC_OK,
            Err(e) => fail_engine(e),
        }
    })
}

/// Name of joint `index` (chain order from the base) as a NUL-terminated
/// string owned by the model, valid while the model lives. Real-time safe.
///
/// # Safety
/// `model` a live model; `name_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_joint_name(
    model: *const fdcc_model,
    index: usize,
    name_out: *mut *const c_char,
) -> fdcc_status {
    ffi_guard!("fdcc_model_joint_name", {
        non_null!(model, name_out);
        // SAFETY: checked non-NULL.
        let m = unsafe { &*model };
        match m.names.get(index) {
            Some(name) => {
                // SAFETY: checked non-NULL.
                unsafe { *name_out = name.as_ptr() };
                FDCC_OK
            }
            None => fail(
                FDCC_ERR_INDEX,
                Failure::Static("joint index is not below the joint count"),
            ),
        }
    })
}

/// Runs `f` on a fresh workspace of the model (these calls allocate one, so
/// a const model can serve many threads).
fn with_data(
    m: &fdcc_model,
    f: impl FnOnce(&engine::Model, &mut engine::Data) -> fdcc_status,
) -> fdcc_status {
    let mut data = engine::Data::new(&m.model);
    f(&m.model, &mut data)
}

/// Pose of the tip link in the base frame at joint positions `q` (length
/// `n` = dof). Not real-time safe (allocates a workspace).
///
/// # Safety
/// `model` a live model; `q` n readable doubles; `pose_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_forward_kinematics(
    model: *const fdcc_model,
    q: *const f64,
    n: usize,
    pose_out: *mut fdcc_pose,
) -> fdcc_status {
    ffi_guard!("fdcc_model_forward_kinematics", {
        non_null!(model, q, pose_out);
        // SAFETY: checked non-NULL; lengths by contract.
        unsafe {
            with_kinematics(&*model, q, n, |model, data| {
                let pose = engine::frame_pose(model, data, model.tip());
                *pose_out = fdcc_pose::from_transform(&pose);
                FDCC_OK
            })
        }
    })
}

/// The size check, the input slice and forward kinematics the kinematic
/// queries share; `f` reads the result.
///
/// # Safety
/// `q` n readable doubles.
unsafe fn with_kinematics(
    m: &fdcc_model,
    q: *const f64,
    n: usize,
    f: impl FnOnce(&engine::Model, &mut engine::Data) -> fdcc_status,
) -> fdcc_status {
    expect_len!("n", n, m.model.dof());
    // SAFETY: n readable doubles by contract.
    let q = unsafe { input(q, n) };
    with_data(m, |model, data| {
        match engine::forward_kinematics(model, data, q) {
            Ok(()) => f(model, data),
            Err(e) => fail_engine(e),
        }
    })
}

/// Pose in the base frame of any link on the chain at joint positions `q`.
/// Not real-time safe.
///
/// # Safety
/// As `fdcc_model_forward_kinematics`; `link` NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_link_pose(
    model: *const fdcc_model,
    link: *const c_char,
    q: *const f64,
    n: usize,
    pose_out: *mut fdcc_pose,
) -> fdcc_status {
    ffi_guard!("fdcc_model_link_pose", {
        non_null!(model, link, q, pose_out);
        // SAFETY: checked non-NULL, NUL-terminated by contract.
        let name = match unsafe { text(link, "link") } {
            Ok(s) => s,
            Err(s) => return s,
        };
        // SAFETY: checked non-NULL; lengths by contract.
        unsafe {
            with_kinematics(&*model, q, n, |model, data| {
                let Some(frame) = model.frame_id(name) else {
                    return fail(
                        FDCC_ERR_UNKNOWN_LINK,
                        Failure::Static("link is not on the model's chain"),
                    );
                };
                *pose_out = fdcc_pose::from_transform(&engine::frame_pose(model, data, frame));
                FDCC_OK
            })
        }
    })
}

/// Jacobian of the tip at `q`: 6 x n, column-major (`out6n[6 * j + i]` is row
/// i of column j), rows `[v; w]`, base frame, reference point at the tip
/// frame origin (as KDL's ChainJntToJacSolver). `out6n` holds 6n doubles.
/// Not real-time safe.
///
/// # Safety
/// `q` n readable doubles; `out6n` 6n writable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_jacobian(
    model: *const fdcc_model,
    q: *const f64,
    n: usize,
    out6n: *mut f64,
) -> fdcc_status {
    ffi_guard!("fdcc_model_jacobian", {
        non_null!(model, q, out6n);
        // SAFETY: checked non-NULL; lengths by contract (6n writable doubles;
        // nalgebra is column-major).
        unsafe {
            with_kinematics(&*model, q, n, |model, data| {
                output(engine::jacobian(model, data, model.tip()).as_slice(), out6n);
                FDCC_OK
            })
        }
    })
}

/// Joint-space inertia H(q) from the URDF inertias (CRBA): n x n,
/// column-major (symmetric). `out_nn` holds n*n doubles. Not real-time safe.
///
/// # Safety
/// `q` n readable doubles; `out_nn` n*n writable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_mass_matrix(
    model: *const fdcc_model,
    q: *const f64,
    n: usize,
    out_nn: *mut f64,
) -> fdcc_status {
    ffi_guard!("fdcc_model_mass_matrix", {
        non_null!(model, q, out_nn);
        // SAFETY: checked non-NULL.
        let m = unsafe { &*model };
        expect_len!("n", n, m.model.dof());
        // SAFETY: n readable doubles by contract.
        let q = unsafe { input(q, n) };
        with_data(m, |model, data| match engine::crba(model, data, q) {
            // SAFETY: n*n writable doubles by contract.
            Ok(h) => unsafe {
                output(h.as_slice(), out_nn);
                FDCC_OK
            },
            Err(e) => fail_engine(e),
        })
    })
}

/// Inverse dynamics (RNEA) on the URDF inertias: the joint torques (N m or N)
/// for accelerations `qdd` at state `(q, qd)` under gravity `gravity3` (base
/// frame, m/s^2, e.g. {0, 0, -9.81}). All arrays length n. Not real-time safe.
///
/// # Safety
/// `q`, `qd`, `qdd` n readable doubles; `gravity3` 3; `tau_out` n writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_inverse_dynamics(
    model: *const fdcc_model,
    q: *const f64,
    qd: *const f64,
    qdd: *const f64,
    gravity3: *const f64,
    n: usize,
    tau_out: *mut f64,
) -> fdcc_status {
    ffi_guard!("fdcc_model_inverse_dynamics", {
        non_null!(model, q, qd, qdd, gravity3, tau_out);
        // SAFETY: checked non-NULL; lengths by contract.
        unsafe {
            joint_dynamics(
                &*model,
                q,
                qd,
                qdd,
                gravity3,
                n,
                tau_out,
                |m, d, q, qd, qdd, g| engine::rnea(m, d, q, qd, qdd, g, None),
            )
        }
    })
}

/// The algorithm of type `(q, qd, x, gravity) -> joint vector` the two
/// dynamics calls share, after their NULL checks.
///
/// # Safety
/// `q`, `qd`, `x` n readable doubles; `gravity3` 3; `out` n writable.
#[allow(clippy::too_many_arguments)] // the C signature's arguments, one for one
unsafe fn joint_dynamics(
    m: &fdcc_model,
    q: *const f64,
    qd: *const f64,
    x: *const f64,
    gravity3: *const f64,
    n: usize,
    out: *mut f64,
    algorithm: impl for<'d> FnOnce(
        &engine::Model,
        &'d mut engine::Data,
        &[f64],
        &[f64],
        &[f64],
        &[f64; 3],
    ) -> engine::Result<&'d [f64]>,
) -> fdcc_status {
    expect_len!("n", n, m.model.dof());
    // SAFETY: lengths by contract.
    let (q, qd, x, g) = unsafe { (input(q, n), input(qd, n), input(x, n), input(gravity3, 3)) };
    let g = [g[0], g[1], g[2]];
    with_data(m, |model, data| {
        match algorithm(model, data, q, qd, x, &g) {
            // SAFETY: n writable doubles by contract.
            Ok(result) => unsafe {
                output(result, out);
                FDCC_OK
            },
            Err(e) => fail_engine(e),
        }
    })
}

/// Forward dynamics (ABA) on the URDF inertias: joint accelerations at state
/// `(q, qd)` under joint torques `tau` and gravity `gravity3` (base frame).
/// All arrays length n. Not real-time safe.
///
/// # Safety
/// `q`, `qd`, `tau` n readable doubles; `gravity3` 3; `qdd_out` n writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_forward_dynamics(
    model: *const fdcc_model,
    q: *const f64,
    qd: *const f64,
    tau: *const f64,
    gravity3: *const f64,
    n: usize,
    qdd_out: *mut f64,
) -> fdcc_status {
    ffi_guard!("fdcc_model_forward_dynamics", {
        non_null!(model, q, qd, tau, gravity3, qdd_out);
        // SAFETY: checked non-NULL; lengths by contract.
        unsafe {
            joint_dynamics(
                &*model,
                q,
                qd,
                tau,
                gravity3,
                n,
                qdd_out,
                |m, d, q, qd, tau, g| engine::aba(m, d, q, qd, tau, g, None),
            )
        }
    })
}

/// Forward dynamics of the controller's virtual model (Section III): the
/// chain's kinematics with `link_mass` on every moving link and the
/// end-effector inertia of `params` at the origin of `compliance_link`, no
/// gravity, under joint torques `tau` and a wrench at the compliance point
/// (base axes). All arrays length n. Not real-time safe.
///
/// # Safety
/// Pointers as for `fdcc_model_forward_dynamics`; `compliance_link`
/// NUL-terminated; `params` and `wrench` readable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_model_virtual_forward_dynamics(
    model: *const fdcc_model,
    compliance_link: *const c_char,
    params: *const fdcc_params,
    q: *const f64,
    qd: *const f64,
    tau: *const f64,
    wrench: *const fdcc_wrench,
    n: usize,
    qdd_out: *mut f64,
) -> fdcc_status {
    ffi_guard!("fdcc_model_virtual_forward_dynamics", {
        non_null!(model, compliance_link, params, q, qd, tau, wrench, qdd_out);
        // SAFETY: checked non-NULL.
        let m = unsafe { &*model };
        expect_len!("n", n, m.model.dof());
        // SAFETY: checked non-NULL.
        let p = match unsafe { (*params).to_engine() } {
            Ok(p) => p,
            Err(s) => return s,
        };
        // SAFETY: checked non-NULL, NUL-terminated by contract.
        let name = match unsafe { text(compliance_link, "compliance_link") } {
            Ok(s) => s,
            Err(s) => return s,
        };
        let Some(frame) = m.model.frame_id(name) else {
            return fail(
                FDCC_ERR_UNKNOWN_LINK,
                Failure::Static("compliance_link is not on the model's chain"),
            );
        };
        let vm = match engine::VirtualModel::new(&m.model, frame, &p) {
            Ok(vm) => vm,
            Err(e) => return fail_engine(e),
        };
        // SAFETY: lengths by contract.
        let (q, qd, tau, w) = unsafe {
            (
                input(q, n),
                input(qd, n),
                input(tau, n),
                (*wrench).to_array(),
            )
        };
        with_data(m, |model, data| {
            match vm.forward_dynamics(model, data, q, qd, tau, &w) {
                // SAFETY: n writable doubles by contract.
                Ok(qdd) => unsafe {
                    output(qdd, qdd_out);
                    FDCC_OK
                },
                Err(e) => fail_engine(e),
            }
        })
    })
}
