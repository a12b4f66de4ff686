//! The physically plausible Phong BRDF: `vzorek::brdf::Phong`.

use core::ffi::c_int;

use crate::error::{code, VZOREK_ERROR_NULL_POINTER, VZOREK_OK};
use crate::opaque::{fits, load, store, TAG_BASE};
use crate::types::{vzorek_vec2, vzorek_vec3};
use glam::Vec3;
use vzorek::brdf::{Component, Phong, Selection};

/// How `vzorek_phong_sample` picks the diffuse or the glossy component. A `uint32_t`, so an
/// unknown value is rejected rather than undefined behaviour.
pub type vzorek_selection = u32;
/// By reflectance: `c_d = m_d / (m_d + m_s)`; never absorbs (except glossy directions
/// under the horizon). The returned pdf is the mixture `c_d p_d + c_s p_s`.
pub const VZOREK_SELECTION_REFLECTANCE: vzorek_selection = 0;
/// Russian roulette: `c_d = m_d`, `c_s = m_s`, absorbed with probability `1 − m_d − m_s`.
pub const VZOREK_SELECTION_REFLECTANCE_WITH_ABSORPTION: vzorek_selection = 1;
/// By value (Embree's choice, resampled importance sampling): one candidate per component,
/// chosen in proportion to its one-sample estimate. The returned pdf is `1/W`, right for
/// `value · cos / pdf` but not a density: use `vzorek_phong_pdf` inside MIS weights.
pub const VZOREK_SELECTION_VALUE: vzorek_selection = 2;

/// A BRDF component.
pub type vzorek_component = u32;
/// The Lambertian term `ρ_d / π`, sampled with the cosine-weighted hemisphere.
pub const VZOREK_COMPONENT_DIFFUSE: vzorek_component = 0;
/// The lobe `ρ_s (n + 2)/(2π) cosⁿ α` around the mirror direction.
pub const VZOREK_COMPONENT_GLOSSY: vzorek_component = 1;

/// `uint64_t` words of a `vzorek_phong`.
pub const VZOREK_PHONG_WORDS: usize = 15;
const _: () = assert!(fits::<Phong>(VZOREK_PHONG_WORDS));
const TAG_PHONG: u32 = TAG_BASE | 0x5048;

/// A Phong material `f = ρ_d/π + ρ_s (n + 2)/(2π) cosⁿ α` with `ρ_d + ρ_s ≤ 1` per channel
/// (Lafortune and Willems 1994). Initialise with `vzorek_phong_init`; copy freely. The
/// fields are private.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct vzorek_phong {
    /// Private: tag.
    pub tag: u32,
    /// Private: reserved, 0.
    pub reserved: u32,
    /// Private: the material and its precomputed selection probabilities.
    pub opaque: [u64; VZOREK_PHONG_WORDS],
}

/// One sampled direction of a BRDF.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct vzorek_brdf_sample {
    /// The sampled direction ω_i, unit length, away from the surface.
    pub wi: vzorek_vec3,
    /// The density the estimator divides by, per steradian (see `vzorek_selection`).
    pub pdf: f32,
    /// The whole BRDF f(ω_o, ω_i): not multiplied by the cosine, not divided by the pdf.
    pub value: vzorek_vec3,
    /// ω_i · N with the normalised normal (> 0).
    pub cos_theta: f32,
    /// The component whose sampler produced `wi` (`VZOREK_COMPONENT_…`).
    pub component: vzorek_component,
}

fn selection(value: vzorek_selection) -> Option<Selection> {
    match value {
        VZOREK_SELECTION_REFLECTANCE => Some(Selection::Reflectance),
        VZOREK_SELECTION_REFLECTANCE_WITH_ABSORPTION => Some(Selection::ReflectanceWithAbsorption),
        VZOREK_SELECTION_VALUE => Some(Selection::Value),
        _ => None,
    }
}

fn component(value: vzorek_component) -> Option<Component> {
    match value {
        VZOREK_COMPONENT_DIFFUSE => Some(Component::Diffuse),
        VZOREK_COMPONENT_GLOSSY => Some(Component::Glossy),
        _ => None,
    }
}

/// The Phong material behind `p`, if `p` is a non-null initialised object.
///
/// # Safety
/// `p` is NULL or points to a `vzorek_phong` (initialised or zeroed).
unsafe fn phong<'a>(p: *const vzorek_phong) -> Option<&'a Phong> {
    // SAFETY: the caller's contract.
    match unsafe { p.as_ref() } {
        // SAFETY: only `vzorek_phong_init` writes the tag, right after storing a `Phong`.
        Some(c) if c.tag == TAG_PHONG => {
            Some(unsafe { load::<Phong, VZOREK_PHONG_WORDS>(&c.opaque) })
        }
        _ => None,
    }
}

/// Initialises `*p` with diffuse and specular reflectances (per channel, in [0, 1]) and the
/// lobe exponent n ≥ 0.
///
/// Returns `VZOREK_OK`; `VZOREK_ERROR_NULL_POINTER`; `VZOREK_ERROR_NON_FINITE` (a NaN or
/// infinite argument); `VZOREK_ERROR_OUT_OF_RANGE` (a reflectance outside [0, 1], a
/// negative exponent); `VZOREK_ERROR_ENERGY_NOT_CONSERVED` (`diffuse + specular > 1` in a
/// channel). On failure `*p` is empty: every call on it returns 0 / `false`.
///
/// # Safety
/// `p` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn vzorek_phong_init(
    p: *mut vzorek_phong,
    diffuse: vzorek_vec3,
    specular: vzorek_vec3,
    exponent: f32,
) -> c_int {
    if p.is_null() {
        return VZOREK_ERROR_NULL_POINTER;
    }
    let mut out = vzorek_phong {
        tag: 0,
        reserved: 0,
        opaque: [0; VZOREK_PHONG_WORDS],
    };
    let status = match Phong::new(diffuse.into(), specular.into(), exponent) {
        Ok(phong) => {
            store::<Phong, VZOREK_PHONG_WORDS>(&mut out.opaque, phong);
            out.tag = TAG_PHONG;
            VZOREK_OK
        }
        Err(e) => code(&e),
    };
    // SAFETY: non-null and writable by the contract.
    unsafe { p.write(out) };
    status
}

/// Samples a direction for the outgoing direction `wo` at a surface with normal `n` (any
/// length), choosing the component with `u_select` by `selection` and the direction with
/// `u`. Writes `*out` and returns `true`; returns `false` (absorbed, `*out` untouched) when
/// `wo` is below the surface, the glossy direction falls under the horizon, Russian
/// roulette absorbs, or an argument is NULL, empty or unknown.
///
/// # Safety
/// `p` is NULL or points to a `vzorek_phong` (initialised or zeroed); `out` is NULL or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn vzorek_phong_sample(
    p: *const vzorek_phong,
    wo: vzorek_vec3,
    n: vzorek_vec3,
    u_select: f32,
    u: vzorek_vec2,
    selection_kind: vzorek_selection,
    out: *mut vzorek_brdf_sample,
) -> bool {
    // SAFETY: the function's contract.
    let (Some(p), Some(s)) = (unsafe { phong(p) }, selection(selection_kind)) else {
        return false;
    };
    if out.is_null() {
        return false;
    }
    match p.sample(wo.into(), n.into(), u_select, u.into(), s) {
        Some(s) => {
            let sample = vzorek_brdf_sample {
                wi: s.wi.into(),
                pdf: s.pdf,
                value: s.value.into(),
                cos_theta: s.cos_theta,
                component: match s.component {
                    Component::Diffuse => VZOREK_COMPONENT_DIFFUSE,
                    Component::Glossy => VZOREK_COMPONENT_GLOSSY,
                },
            };
            // SAFETY: non-null and writable by the contract.
            unsafe { out.write(sample) };
            true
        }
        None => false,
    }
}

/// The BRDF `f(wo, wi)` per channel (0 when either direction is below the surface); zero
/// for NULL or an empty material.
///
/// # Safety
/// `p` is NULL or points to a `vzorek_phong` (initialised or zeroed).
#[no_mangle]
pub unsafe extern "C" fn vzorek_phong_eval(
    p: *const vzorek_phong,
    wo: vzorek_vec3,
    wi: vzorek_vec3,
    n: vzorek_vec3,
) -> vzorek_vec3 {
    // SAFETY: the function's contract.
    unsafe { phong(p) }.map_or_else(Default::default, |p| {
        p.eval(wo.into(), wi.into(), n.into()).into()
    })
}

/// The sampling density of `wi` under `selection`, per steradian (the mixture
/// `c_d p_d + c_s p_s`; for `VZOREK_SELECTION_VALUE` a deterministic stand-in fit for MIS
/// weights); 0 for NULL, an empty material or an unknown selection.
///
/// # Safety
/// As `vzorek_phong_eval`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_phong_pdf(
    p: *const vzorek_phong,
    wo: vzorek_vec3,
    wi: vzorek_vec3,
    n: vzorek_vec3,
    selection_kind: vzorek_selection,
) -> f32 {
    // SAFETY: the function's contract.
    match (unsafe { phong(p) }, selection(selection_kind)) {
        (Some(p), Some(s)) => p.pdf(wo.into(), wi.into(), n.into(), s),
        _ => 0.0,
    }
}

/// The directional albedo `∫ f cos θ_i dω_i` for `wo` (the glossy part clipped at the
/// horizon); zero for NULL or an empty material.
///
/// # Safety
/// As `vzorek_phong_eval`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_phong_albedo(
    p: *const vzorek_phong,
    wo: vzorek_vec3,
    n: vzorek_vec3,
) -> vzorek_vec3 {
    // SAFETY: the function's contract.
    unsafe { phong(p) }.map_or_else(Default::default, |p| p.albedo(wo.into(), n.into()).into())
}

/// The probabilities `(c_d, c_s)` with which `selection` picks the diffuse and the glossy
/// component, written to `*diffuse` and `*glossy`. Returns `false` (nothing written) for a
/// NULL argument, an empty material or an unknown selection.
///
/// # Safety
/// As `vzorek_phong_eval`; `diffuse` and `glossy` are NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn vzorek_phong_selection_probabilities(
    p: *const vzorek_phong,
    selection_kind: vzorek_selection,
    diffuse: *mut f32,
    glossy: *mut f32,
) -> bool {
    // SAFETY: the function's contract.
    let (Some(p), Some(s)) = (unsafe { phong(p) }, selection(selection_kind)) else {
        return false;
    };
    if diffuse.is_null() || glossy.is_null() {
        return false;
    }
    let (c_d, c_s) = p.selection_probabilities(s);
    // SAFETY: both non-null and writable by the contract.
    unsafe {
        diffuse.write(c_d);
        glossy.write(c_s);
    }
    true
}

/// A direction from one component's sampler alone (cosine hemisphere around `n`, or the
/// lobe around the mirror direction), written to `*wi`; `false` when it falls under the
/// horizon, `wo` is below the surface, or an argument is NULL, empty or unknown.
///
/// # Safety
/// As `vzorek_phong_eval`; `wi` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn vzorek_phong_sample_component(
    p: *const vzorek_phong,
    component_kind: vzorek_component,
    wo: vzorek_vec3,
    n: vzorek_vec3,
    u: vzorek_vec2,
    wi: *mut vzorek_vec3,
) -> bool {
    // SAFETY: the function's contract.
    let (Some(p), Some(c)) = (unsafe { phong(p) }, component(component_kind)) else {
        return false;
    };
    match p.sample_component(c, wo.into(), n.into(), u.into()) {
        Some(direction) if !wi.is_null() => {
            // SAFETY: non-null and writable by the contract.
            unsafe { wi.write(direction.into()) };
            true
        }
        _ => false,
    }
}

/// One component's BRDF term (`ρ_d/π` or the glossy lobe); the two sum to
/// `vzorek_phong_eval`. Zero for NULL, an empty material or an unknown component.
///
/// # Safety
/// As `vzorek_phong_eval`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_phong_eval_component(
    p: *const vzorek_phong,
    component_kind: vzorek_component,
    wo: vzorek_vec3,
    wi: vzorek_vec3,
    n: vzorek_vec3,
) -> vzorek_vec3 {
    // SAFETY: the function's contract.
    match (unsafe { phong(p) }, component(component_kind)) {
        (Some(p), Some(c)) => p.eval_component(c, wo.into(), wi.into(), n.into()).into(),
        _ => Vec3::ZERO.into(),
    }
}

/// One component's sampling density at `wi`, per steradian; 0 for NULL, an empty material
/// or an unknown component.
///
/// # Safety
/// As `vzorek_phong_eval`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_phong_pdf_component(
    p: *const vzorek_phong,
    component_kind: vzorek_component,
    wo: vzorek_vec3,
    wi: vzorek_vec3,
    n: vzorek_vec3,
) -> f32 {
    // SAFETY: the function's contract.
    match (unsafe { phong(p) }, component(component_kind)) {
        (Some(p), Some(c)) => p.pdf_component(c, wo.into(), wi.into(), n.into()),
        _ => 0.0,
    }
}

/// The albedo of the normalised Phong lobe `(n + 2)/(2π) cosⁿ α` at `cos θ_o`, clipped at
/// the horizon (≤ 1; exactly 1 at normal incidence).
#[no_mangle]
pub extern "C" fn vzorek_glossy_albedo(exponent: f32, cos_theta_o: f32) -> f32 {
    vzorek::brdf::glossy_albedo(exponent, cos_theta_o)
}
