//! Beam decks as users write them, against closed forms and against a second way of writing the
//! same structure: PBARL sections (ROD, TUBE, BAR) against the Euler–Bernoulli cantilever
//! (β₁L = 1.875104, Blevins), CBEAM + PBEAM against CBAR + PBAR, CBAR pin flags making a
//! clamped line simply supported (β₁L = π), CBAR offsets against the same bars hung on RBARs,
//! and the refusals of what is not read (a tapered PBEAM, a section type asefin lacks, offsets
//! in the element system).

#![allow(clippy::unwrap_used)]

use std::f64::consts::PI;

use crate::support::{structure, structure_error};

fn frequencies(text: &str, count: usize) -> Vec<f64> {
    structure(text, "beam.bdf")
        .model
        .modes(count)
        .unwrap()
        .frequencies_hz()
}

fn error(text: &str) -> String {
    structure_error(text, "beam.bdf")
}

/// A line of `n` elements along x (length `l`), every element `element` ("CBAR" or "CBEAM")
/// with property 1 given by `property`, oriented by v = (0, 0, 1); the root clamped unless
/// `ends_held`, in which case both ends are clamped. Steel, coupled mass.
fn line(n: usize, l: f64, element: &str, property: &str, extra: &str, ends_held: bool) -> String {
    let mut s =
        format!("PARAM,COUPMASS,1\nMAT1,1,2.1e11,,0.3,7850.\n{property}\nSPC1,1,123456,1\n");
    if ends_held {
        s += &format!("SPC1,1,123456,{}\n", n + 1);
    }
    for g in 0..=n {
        s += &format!("GRID,{},,{:e},0.,0.\n", g + 1, l * g as f64 / n as f64);
    }
    for e in 0..n {
        s += &format!("{element},{},1,{},{},0.,0.,1.\n", e + 1, e + 1, e + 2);
    }
    s + extra
}

/// The first Euler–Bernoulli cantilever frequency [Hz] of bending stiffness E I and mass per
/// length ρ A, length `l`.
fn cantilever_hz(i: f64, area: f64, l: f64) -> f64 {
    (1.875_104_07_f64 / l).powi(2) * (2.1e11 * i / (7850.0 * area)).sqrt() / (2.0 * PI)
}

/// ROD r = 6 mm, TUBE 8/5 mm, BAR 20 × 10 mm: the first two bending frequencies of a
/// cantilever of 30 consistent-mass CBARs within 2e-8 of the closed form with each section's
/// own A and I (the same elements measured 9.2e-9 with a PBAR).
#[test]
fn pbarl_sections_bend_as_their_closed_forms() {
    let (n, l) = (30, 0.8);
    let (r, ro, ri, b, h) = (0.006_f64, 0.008_f64, 0.005_f64, 0.02_f64, 0.01_f64);
    let rod_i = PI * r.powi(4) / 4.0;
    let tube_i = PI * (ro.powi(4) - ri.powi(4)) / 4.0;
    for (property, area, [i_first, i_second]) in [
        (format!("PBARL,1,1,,ROD\n,{r}"), PI * r * r, [rod_i, rod_i]),
        (
            format!("PBARL,1,1,,TUBE\n,{ro},{ri}"),
            PI * (ro * ro - ri * ri),
            [tube_i, tube_i],
        ),
        // v = +z makes plane 1 the xz plane: DIM2 = h along y_e = z bends the thin way.
        (
            format!("PBARL,1,1,,BAR\n,{b},{h}"),
            b * h,
            [b * h.powi(3) / 12.0, h * b.powi(3) / 12.0],
        ),
    ] {
        let f = frequencies(&line(n, l, "CBAR", &property, "", false), 2);
        for (got, i) in f.iter().zip([i_first, i_second]) {
            let want = cantilever_hz(i, area, l);
            assert!(
                (got / want - 1.0).abs() < 2e-8,
                "{property}: {got} Hz vs {want} Hz"
            );
        }
    }
}

/// The same cantilever as CBEAM + PBEAM (end B written as a station, K1 = K2 = 0 for no shear
/// flexibility) and as CBAR + PBAR: the same 8 frequencies to 1e-12; PBEAM's default K1 = K2
/// = 1 is the PBAR with K1 = K2 = 1 (shear area A), a little softer.
#[test]
fn cbeam_with_pbeam_is_the_cbar_with_pbar() {
    let (n, l) = (12, 0.5);
    // PBAR: A, I1, I2, J; PBEAM: A, I1, I2, I12, J.
    let bar_section = "2.e-4,1.667e-9,6.667e-9,3.0e-9";
    let section = "2.e-4,1.667e-9,6.667e-9,,3.0e-9";
    let pbar = frequencies(
        &line(n, l, "CBAR", &format!("PBAR,1,1,{bar_section}"), "", false),
        8,
    );
    let pbeam = format!("PBEAM,1,1,{section}\n,0.,0.\n,YESA,1.0\n,0.,0.");
    let beam = frequencies(&line(n, l, "CBEAM", &pbeam, "", false), 8);
    for (a, b) in pbar.iter().zip(&beam) {
        assert!((a / b - 1.0).abs() < 1e-12, "{pbar:?} vs {beam:?}");
    }
    let shear_pbar = format!("PBAR,1,1,{bar_section}\n,,,,,,,,\n,1.,1.");
    let shear_pbar = frequencies(&line(n, l, "CBAR", &shear_pbar, "", false), 8);
    let default_pbeam = frequencies(
        &line(n, l, "CBEAM", &format!("PBEAM,1,1,{section}"), "", false),
        8,
    );
    for ((a, b), euler) in shear_pbar.iter().zip(&default_pbeam).zip(&pbar) {
        assert!(
            (a / b - 1.0).abs() < 1e-12,
            "{shear_pbar:?} vs {default_pbeam:?}"
        );
        assert!(
            b < euler,
            "shear flexibility lowers every bending mode: {b} vs {euler}"
        );
    }
}

/// 24 CBARs clamped at both ends by SPC1, the first and last bars pinned about y and z at the
/// supports (PA = 56, PB = 56): the simply supported beam, β₁L = π in both planes, within 5e-7
/// (the element measured 2.0e-7 in asefin-modal's test of the same line).
#[test]
fn pin_flags_make_a_clamped_line_simply_supported() {
    let (n, l, b, h) = (24, 1.2, 0.02_f64, 0.01_f64);
    let mut text = line(n, l, "CBAR", &format!("PBARL,1,1,,BAR\n,{b},{h}"), "", true);
    text = text.replace("CBAR,1,1,1,2,0.,0.,1.\n", "CBAR,1,1,1,2,0.,0.,1.\n,56\n");
    text = text.replace(
        &format!("CBAR,{n},1,{n},{},0.,0.,1.\n", n + 1),
        &format!("CBAR,{n},1,{n},{},0.,0.,1.\n,,56\n", n + 1),
    );
    let f = frequencies(&text, 2);
    for (got, i) in f.iter().zip([b * h.powi(3) / 12.0, h * b.powi(3) / 12.0]) {
        let want = PI * PI / (l * l) * (2.1e11 * i / (7850.0 * b * h)).sqrt() / (2.0 * PI);
        assert!((got / want - 1.0).abs() < 5e-7, "{got} Hz vs {want} Hz");
    }
}

/// Bars whose end A is offset (25, 0, 40) mm and end B (−10, 15, 20) mm from their grids
/// (W1A–W3B, OFFT GGG; unequal, so a sign slip is no mirror image) against bars between grids
/// at the offset points, each joined to its axis grid by an RBAR: the same 8 frequencies to
/// 1e-9.
#[test]
fn cbar_offsets_are_rigid_bars_to_the_grids() {
    let (n, l) = (8, 0.6);
    let (wa, wb) = ([0.025, 0.0, 0.04], [-0.01, 0.015, 0.02]);
    let property = "PBAR,1,1,2.e-4,1.667e-9,6.667e-9,3.0e-9";
    let mut offset = line(n, l, "CBAR", property, "", false);
    for e in 0..n {
        offset = offset.replace(
            &format!("CBAR,{},1,{},{},0.,0.,1.\n", e + 1, e + 1, e + 2),
            &format!(
                "CBAR,{},1,{},{},0.,0.,1.\n,,,{},{},{},{},{},{}\n",
                e + 1,
                e + 1,
                e + 2,
                wa[0],
                wa[1],
                wa[2],
                wb[0],
                wb[1],
                wb[2]
            ),
        );
    }
    let mut linked =
        format!("PARAM,COUPMASS,1\nMAT1,1,2.1e11,,0.3,7850.\n{property}\nSPC1,1,123456,1\n");
    let x = |g: usize| l * g as f64 / n as f64;
    for g in 0..=n {
        linked += &format!("GRID,{},,{:e},0.,0.\n", g + 1, x(g));
    }
    for e in 0..n {
        // Element e's ends: grid 101 + 2e at axis e + w_A, 102 + 2e at axis e + 1 + w_B.
        let (a, b) = (101 + 2 * e, 102 + 2 * e);
        linked += &format!("GRID,{a},,{:e},{:e},{:e}\n", x(e) + wa[0], wa[1], wa[2]);
        linked += &format!("GRID,{b},,{:e},{:e},{:e}\n", x(e + 1) + wb[0], wb[1], wb[2]);
        linked += &format!("RBAR,{},{},{a},123456,,,123456\n", 301 + 2 * e, e + 1);
        linked += &format!("RBAR,{},{},{b},123456,,,123456\n", 302 + 2 * e, e + 2);
        linked += &format!("CBAR,{},1,{a},{b},0.,0.,1.\n", e + 1);
    }
    let (a, b) = (frequencies(&offset, 8), frequencies(&linked, 8));
    for (x, y) in a.iter().zip(&b) {
        assert!((x / y - 1.0).abs() < 1e-9, "{a:?} vs {b:?}");
    }
}

#[test]
fn beams_asefin_does_not_read_are_named() {
    let grids = "MAT1,1,2.1e11,,0.3,7850.\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\n";
    for (cards, wants) in [
        (
            "PBEAM,1,1,2.e-4,1.e-9,1.e-9,,2.e-9\n,NO,1.0,3.e-4\nCBEAM,1,1,1,2,0.,0.,1.\n",
            &["beam.bdf:4", "PBEAM 1", "tapered"][..],
        ),
        ("PBARL,1,1,,HAT\n,1.,1.,.1,.2\n", &["PBARL 1", "\"HAT\""]),
        (
            "PBAR,1,1,2.e-4,1.e-9,1.e-9,2.e-9\nCBAR,1,1,1,2,0.,0.,1.,GOO\n,,,0.,0.,0.1\n",
            &["CBAR 1", "element system"],
        ),
        (
            "PBAR,1,1,2.e-4,1.e-9,1.e-9,2.e-9\nCBAR,1,1,1,2,0.,0.,1.\n,4,4\n",
            &["CBAR 1", "pin flags"],
        ),
        // An OFFT letter that is neither G nor O, even without offsets.
        (
            "PBAR,1,1,2.e-4,1.e-9,1.e-9,2.e-9\nCBAR,1,1,1,2,0.,0.,1.,GXX\n",
            &["CBAR 1", "OFFT"],
        ),
        // A CBAR takes a PBAR or PBARL, a CBEAM a PBEAM or PBEAML.
        (
            "PBEAM,1,1,2.e-4,1.e-9,1.e-9,,2.e-9\nCBAR,1,1,1,2,0.,0.,1.\n",
            &["CBAR 1", "PBAR or PBARL"],
        ),
        // PBEAML end B with a blank SO (YES) and another radius: tapered, refused.
        (
            "PBEAML,1,1,,ROD\n,0.01,0.,,1.0,0.02\nCBEAM,1,1,1,2,0.,0.,1.\n",
            &["PBEAML 1", "tapered"],
        ),
        // Fields past a PBARL's NSM are no part of its layout.
        ("PBARL,1,1,,ROD\n,0.01,0.,7.\n", &["PBARL 1", "past what"]),
    ] {
        let e = error(&format!("{grids}{cards}"));
        assert!(wants.iter().all(|w| e.contains(w)), "{cards}: {e}");
    }
}
