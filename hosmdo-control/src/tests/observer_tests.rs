//! HOSMDO: convergence orders of the three schemes, the implicit step re-plugged into its
//! own backward-Euler equations, exact discrete sliding, bounded root solve.

use super::support::{disturbance, known_input, max_errors, measurement};
use crate::error::ControlError;
use crate::observer::{
    sliding_root, Discretization, HosmdoGains, HosmdoObserver, MAX_BISECTION_ITERATIONS,
    MAX_SOLVER_ITERATIONS,
};
use std::println;

const TABLE1_HOSMDO1: HosmdoGains<3> = HosmdoGains::new(10.0, [100.0, 100.0, 30.0]);
/// n = 2 gains for the synthetic signal (|f''| <= 1.25 needs beta_2 > 1.25; Table 1's
/// HOSMDO2/3 gains are sized for the paper's much slower f2, f3).
const TEST_N2: HosmdoGains<2> = HosmdoGains::new(5.0, [4.5, 5.5]);

const STEPS: [f64; 3] = [2e-3, 1e-3, 5e-4];

fn errors_n3(scheme: Discretization) -> [[f64; 3]; 3] {
    STEPS.map(|h| max_errors(scheme, 1.0, TABLE1_HOSMDO1, h, 10.0, 20.0))
}

fn errors_n2(scheme: Discretization) -> [[f64; 2]; 3] {
    STEPS.map(|h| max_errors(scheme, 0.1, TEST_N2, h, 10.0, 20.0))
}

/// error(h) / error(h/2) for estimate j, both halvings.
fn ratios<const N: usize>(errors: &[[f64; N]; 3], j: usize) -> [f64; 2] {
    [errors[0][j] / errors[1][j], errors[1][j] / errors[2][j]]
}

fn assert_ratio_in<const N: usize>(
    label: &str,
    errors: &[[f64; N]; 3],
    j: usize,
    lo: f64,
    hi: f64,
) {
    for r in ratios(errors, j) {
        assert!(
            (lo..=hi).contains(&r),
            "{label} estimate {j}: ratio {r} outside [{lo}, {hi}] (errors {errors:?})"
        );
    }
}

#[test]
fn euler_converges_first_order() {
    let e3 = errors_n3(Discretization::Euler);
    let e2 = errors_n2(Discretization::Euler);
    println!("euler n=3 {e3:?}\neuler n=2 {e2:?}");
    // O(h) in every estimate: halving h halves the error. f' of n = 3 still carries a
    // higher-order part at these steps (ratio 2.85, 2.5, then 2.3 at 0.25 ms).
    assert_ratio_in("euler n=3", &e3, 0, 1.8, 2.2);
    assert_ratio_in("euler n=3", &e3, 1, 1.8, 3.0);
    assert_ratio_in("euler n=3", &e3, 2, 1.8, 2.2);
    for j in 0..2 {
        assert_ratio_in("euler n=2", &e2, j, 1.8, 2.2);
    }
    // And it does converge to the truth: f within 2 h at h = 0.5 ms.
    assert!(e3[2][0] < 2.0 * STEPS[2] && e2[2][0] < 2.0 * STEPS[2]);
}

#[test]
fn taylor_converges_and_beats_euler_on_derivatives() {
    let t3 = errors_n3(Discretization::Taylor);
    let e3 = errors_n3(Discretization::Euler);
    println!("taylor n=3 {t3:?}");
    // f keeps an O(h) bias from holding g over the step (h/2 g'), whatever the Taylor terms.
    assert_ratio_in("taylor n=3", &t3, 0, 1.7, 2.4);
    // The Taylor terms make f' converge faster than first order.
    assert_ratio_in("taylor n=3", &t3, 1, 2.5, 3.6);
    assert_ratio_in("taylor n=3", &t3, 2, 1.7, 2.4);
    for (t, e) in t3.iter().zip(e3.iter()) {
        assert!(
            t[0] < 0.7 * e[0] && t[1] < e[1],
            "taylor {t:?} vs euler {e:?}"
        );
    }
}

#[test]
fn implicit_converges_faster_and_far_below_euler() {
    let i3 = errors_n3(Discretization::Implicit);
    let i2 = errors_n2(Discretization::Implicit);
    let e3 = errors_n3(Discretization::Euler);
    let e2 = errors_n2(Discretization::Euler);
    println!("implicit n=3 {i3:?}\nimplicit n=2 {i2:?}");
    // Second order in f (set by the trapezoid of g: h^2/12 g'') and in f'; first order in
    // the top derivative (backward differences: f'' - 3/2 h f''').
    assert_ratio_in("implicit n=3", &i3, 0, 3.6, 4.4);
    assert_ratio_in("implicit n=3", &i3, 1, 3.4, 4.4);
    assert_ratio_in("implicit n=3", &i3, 2, 1.8, 2.2);
    assert_ratio_in("implicit n=2", &i2, 0, 3.6, 4.4);
    assert_ratio_in("implicit n=2", &i2, 1, 1.8, 2.2);
    // Much better than the paper's Euler at the same step.
    for k in 0..3 {
        assert!(
            i3[k][0] * 1000.0 < e3[k][0],
            "f: {:?} vs {:?}",
            i3[k],
            e3[k]
        );
        assert!(
            i3[k][1] * 500.0 < e3[k][1],
            "f': {:?} vs {:?}",
            i3[k],
            e3[k]
        );
        assert!(
            i3[k][2] * 50.0 < e3[k][2],
            "f'': {:?} vs {:?}",
            i3[k],
            e3[k]
        );
        assert!(i2[k][0] * 1000.0 < e2[k][0] && i2[k][1] * 10.0 < e2[k][1]);
    }
    // Absolute accuracy at 1 ms: matches the truncation error the theory predicts.
    assert!(
        i3[1][0] < 4e-7 && i3[1][1] < 2.5e-6 && i3[1][2] < 1.8e-3,
        "{:?}",
        i3[1]
    );
}

/// [a]^p with a general pow, independent of the observer's exact forms.
fn signed_pow(a: f64, p: f64) -> f64 {
    if a == 0.0 {
        0.0
    } else {
        a.abs().powf(p) * a.signum()
    }
}

/// Re-plugs an implicit step into backward Euler of Eq. (25) and returns the largest
/// residual relative to the size of the terms.
fn backward_euler_residual<const N: usize>(
    before: &HosmdoObserver<N>,
    after: &HosmdoObserver<N>,
    switching: f64,
    x: f64,
    mean_g: f64,
    h: f64,
) -> f64 {
    let n = N as f64;
    let gains = before.gains();
    let beta = |i: usize| {
        if i == 0 {
            gains.beta0
        } else {
            gains.betas[i - 1]
        }
    };
    let sigma = after.sigma();
    let (z0, z) = (before.z0(), before.states());
    let (z0_new, z_new) = (after.z0(), after.states());
    assert_eq!(z0_new.to_bits(), (after.epsilon() * x + sigma).to_bits());
    // The set-valued sign: sign(sigma), or any value in [-1, 1] when sigma = 0.
    if sigma == 0.0 {
        assert!(switching.abs() <= 1.0, "switching {switching}");
    } else {
        assert_eq!(switching, sigma.signum());
    }
    let mut worst = 0.0f64;
    let mut check = |terms: &[f64]| {
        let sum: f64 = terms.iter().sum();
        let scale: f64 = terms.iter().map(|t| t.abs()).sum::<f64>() + 1e-300;
        worst = worst.max(sum.abs() / scale);
    };
    // z0' = g + z1 - b0 [sigma]^(n/(n+1)), in sigma form (z0 - eps x).
    check(&[
        z0_new,
        -z0,
        -h * mean_g,
        -h * z_new[0],
        h * beta(0) * signed_pow(sigma, n / (n + 1.0)),
    ]);
    for i in 1..N {
        let pw = (n - i as f64) / (n + 1.0);
        check(&[
            z_new[i - 1],
            -z[i - 1],
            -h * z_new[i],
            h * beta(i) * signed_pow(sigma, pw),
        ]);
    }
    check(&[z_new[N - 1], -z[N - 1], h * beta(N) * switching]);
    worst
}

fn replug<const N: usize>(eps: f64, gains: HosmdoGains<N>, h: f64) -> (usize, usize, u32) {
    // Start far from the truth (x offset) so the first second has many non-sliding steps.
    let mut observer = HosmdoObserver::new(eps, gains, measurement(eps, 0.0) + 0.5).unwrap();
    let (mut sliding, mut reaching, mut most_iterations) = (0, 0, 0);
    for k in 1..=(5.0 / h) as usize {
        let t = k as f64 * h;
        let x = measurement(eps, t);
        let mean_g = 0.5 * (known_input(t - h) + known_input(t));
        let step = observer.absorb_implicit(x, mean_g, h).unwrap();
        let residual =
            backward_euler_residual(&observer, &step.observer, step.switching, x, mean_g, h);
        assert!(residual < 1e-13, "t = {t}: residual {residual}");
        assert_eq!(step.sliding, step.observer.sigma() == 0.0);
        if step.sliding {
            sliding += 1;
        } else {
            reaching += 1;
        }
        most_iterations = most_iterations.max(step.iterations);
        observer = step.observer;
    }
    (sliding, reaching, most_iterations)
}

#[test]
fn implicit_step_solves_its_backward_euler_equations() {
    for h in [1e-2, 1e-3] {
        let (sliding, reaching, iterations) = replug(1.0, TABLE1_HOSMDO1, h);
        println!("n=3 h={h}: {sliding} sliding, {reaching} reaching, <= {iterations} iterations");
        assert!(sliding > 100 && reaching > 10, "{sliding} / {reaching}");
        assert!(iterations <= 10, "{iterations}");
        let (sliding, reaching, iterations) = replug(0.1, TEST_N2, h);
        println!("n=2 h={h}: {sliding} sliding, {reaching} reaching, <= {iterations} iterations");
        assert!(sliding > 100 && reaching > 10, "{sliding} / {reaching}");
        assert!(iterations <= 10);
    }
    // Order 1 (z1 only) and order 4 run through the same code.
    let (s1, r1, _) = replug(1.0, HosmdoGains::new(3.0, [2.0]), 1e-3);
    let (s4, r4, _) = replug(
        1.0,
        HosmdoGains::new(12.0, [60.0, 150.0, 200.0, 100.0]),
        1e-3,
    );
    assert!(
        s1 > 100 && r1 > 0 && s4 > 100 && r4 > 0,
        "{s1} {r1} {s4} {r4}"
    );
}

/// f(t) = c0 + c1 t + c2 t^2 + c3 t^3 with g = 0.4 - 0.2 t (trapezoid exact), eps x' = g + f.
struct Polynomial {
    c: [f64; 4],
}

impl Polynomial {
    fn f(&self, t: f64, j: usize) -> f64 {
        let [c0, c1, c2, c3] = self.c;
        match j {
            0 => c0 + t * (c1 + t * (c2 + t * c3)),
            1 => c1 + t * (2.0 * c2 + t * 3.0 * c3),
            2 => 2.0 * c2 + 6.0 * c3 * t,
            _ => 6.0 * c3,
        }
    }
    fn g(t: f64) -> f64 {
        0.4 - 0.2 * t
    }
    fn x(&self, t: f64) -> f64 {
        let [c0, c1, c2, c3] = self.c;
        0.1 + 0.4 * t - 0.1 * t * t + t * (c0 + t * (c1 / 2.0 + t * (c2 / 3.0 + t * c3 / 4.0)))
    }
}

#[test]
fn implicit_lands_in_exact_discrete_sliding_on_polynomials() {
    let h = 1e-2;
    // Quadratic f (f''' = 0): once sliding, the lag-corrected estimates are exact.
    let quadratic = Polynomial {
        c: [0.3, -0.5, 0.2, 0.0],
    };
    // Cubic f with |f'''| = 0.6 < beta_3: sliding with the sign fixed at -f'''/beta_3.
    let cubic = Polynomial {
        c: [0.3, -0.5, 0.2, 0.1],
    };
    for (poly, exact) in [(&quadratic, true), (&cubic, false)] {
        let mut observer = HosmdoObserver::new(1.0, TABLE1_HOSMDO1, poly.x(0.0)).unwrap();
        let mut landed_at = None;
        let mut worst = [0.0f64; 3];
        for k in 1..=(6.0 / h) as usize {
            let t = k as f64 * h;
            let mean_g = 0.5 * (Polynomial::g(t - h) + Polynomial::g(t));
            let step = observer.absorb_implicit(poly.x(t), mean_g, h).unwrap();
            observer = step.observer;
            match (step.sliding, landed_at) {
                (true, None) => landed_at = Some(t),
                (false, Some(_)) => landed_at = None,
                _ => {}
            }
            if t > 4.0 {
                assert!(step.sliding, "left sliding at {t}");
                assert_eq!(observer.sigma(), 0.0);
                let v_expected = -poly.f(t, 3) / TABLE1_HOSMDO1.betas[2];
                assert!(
                    (step.switching - v_expected).abs() < 1e-6,
                    "{}",
                    step.switching
                );
                let estimates = observer.estimates();
                for j in 0..3 {
                    worst[j] = worst[j].max((estimates[j] - poly.f(t, j)).abs());
                }
            }
        }
        let landed_at = landed_at.expect("never slid");
        println!("exact {exact}: sliding from t = {landed_at}, errors {worst:?}");
        assert!(landed_at < 3.0, "sliding only from {landed_at}");
        if exact {
            assert!(
                worst[0] < 1e-11 && worst[1] < 1e-9 && worst[2] < 1e-7,
                "{worst:?}"
            );
        } else {
            // f'' = z3 lags by 3/2 h f''' (the next backward-difference term).
            let lag = 1.5 * h * poly.f(0.0, 3);
            assert!((worst[2] - lag).abs() < 0.02 * lag, "{worst:?} vs {lag}");
            assert!(worst[0] < 1e-6 && worst[1] < 1e-4, "{worst:?}");
        }
    }
}

#[test]
fn lag_correction_is_the_series_of_equations_md() {
    // Drive both orders somewhere generic, then compare with the spec's closed forms.
    let mut o3 = HosmdoObserver::new(1.0, TABLE1_HOSMDO1, 0.2).unwrap();
    let mut o2 = HosmdoObserver::new(0.1, TEST_N2, 0.2).unwrap();
    let h = 3e-3;
    for k in 1..50 {
        let t = k as f64 * h;
        o3 = o3
            .absorb(Discretization::Implicit, measurement(1.0, t), 0.1, h)
            .unwrap();
        o2 = o2
            .absorb(Discretization::Implicit, measurement(0.1, t), 0.1, h)
            .unwrap();
    }
    let [z1, z2, z3] = *o3.states();
    let e = o3.estimates();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-15 * (1.0 + a.abs().max(b.abs()));
    assert_eq!(o3.lag_step(), h);
    assert!(close(e[0], z1 + h / 2.0 * z2 + h * h / 3.0 * z3), "{e:?}");
    assert!(close(e[1], z2 + h * z3), "{e:?}");
    assert_eq!(e[2], z3);
    let [y1, y2] = *o2.states();
    let e = o2.estimates();
    assert!(close(e[0], y1 + h / 2.0 * y2) && e[1] == y2, "{e:?}");
    // No lag before any implicit absorption (first sample) and for explicit schemes.
    let fresh = HosmdoObserver::new(1.0, TABLE1_HOSMDO1, 0.2).unwrap();
    assert_eq!(fresh.estimates(), [0.0; 3]);
    let explicit = o3.advance(Discretization::Euler, 0.0, h).unwrap();
    assert_eq!(explicit.estimates(), *explicit.states());
}

#[test]
fn sliding_root_is_exact_and_bounded() {
    // Sweep right-hand sides over 40 decades and steps from 1 us to 10 ms.
    let gains = [10.0, 100.0, 100.0];
    let mut most_newton = 0;
    for h in [1e-6, 1e-5, 1e-4, 1e-3, 1e-2] {
        let a = [gains[0] * h, gains[1] * h * h, gains[2] * h * h * h];
        for e in -30..10 {
            let c = 10f64.powi(e) * 1.7;
            let p = |s: f64| s.powi(4) + a[0] * s.powi(3) + a[1] * s * s + a[2] * s - c;
            let (s, iterations) = sliding_root(&a, c, 16);
            let slope = 4.0 * s.powi(3) + 3.0 * a[0] * s * s + 2.0 * a[1] * s + a[2];
            // |p(s)| within a few roundings of the terms: s is the root to ~1 ulp.
            let scale = s.powi(4) + a[0] * s.powi(3) + a[1] * s * s + a[2] * s + c;
            assert!(
                p(s).abs() <= 8.0 * f64::EPSILON * scale,
                "h {h} c {c}: p = {}",
                p(s)
            );
            assert!(s > 0.0 && (p(s) / slope).abs() <= 4.0 * f64::EPSILON * s);
            assert!(iterations <= MAX_SOLVER_ITERATIONS);
            most_newton = most_newton.max(iterations);
            // The bisection fallback alone finds the same root, within its own bound.
            let (s_bisect, bisections) = sliding_root(&a, c, 0);
            assert!(((s_bisect - s) / s).abs() < 1e-14, "{s_bisect} vs {s}");
            assert!(bisections <= MAX_BISECTION_ITERATIONS);
        }
    }
    println!("Newton iterations at most {most_newton}");
    assert!(most_newton <= 10, "Newton took {most_newton}");
}

#[test]
fn observer_rejects_bad_inputs_without_changing() {
    let observer = HosmdoObserver::new(1.0, TABLE1_HOSMDO1, 0.2).unwrap();
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    assert!(matches!(
        HosmdoObserver::new(1.0, TABLE1_HOSMDO1, nan),
        Err(ControlError::NonFiniteInput { .. })
    ));
    assert!(HosmdoObserver::new(0.0, TABLE1_HOSMDO1, 0.0).is_err());
    assert!(HosmdoObserver::new(1.0, HosmdoGains::new(1.0, [1.0, -1.0, 1.0]), 0.0).is_err());
    for scheme in [
        Discretization::Implicit,
        Discretization::Taylor,
        Discretization::Euler,
    ] {
        assert!(observer.absorb(scheme, nan, 0.0, 1e-3).is_err());
        assert!(observer.absorb(scheme, inf, 0.0, 1e-3).is_err());
        assert!(observer.advance(scheme, 0.0, nan).is_err());
        assert!(observer.advance(scheme, 0.0, -1e-3).is_err());
    }
    assert_eq!(
        observer.absorb_implicit(0.3, nan, 1e-3),
        Err(ControlError::NonFiniteInput {
            name: "known_input"
        })
    );
    assert_eq!(
        observer.absorb_implicit(0.3, 0.0, 0.0),
        Err(ControlError::InvalidStepSize)
    );
    assert!(observer.advance(Discretization::Euler, inf, 1e-3).is_err());
    // Finite but overflowing: refused, not stored.
    assert_eq!(
        observer.absorb_implicit(1e308, 1e308, 1e3),
        Err(ControlError::NonFiniteResult { name: "observer" })
    );
    let huge = observer.resample(-1.7e308).unwrap();
    assert!(huge.advance(Discretization::Taylor, 1e308, 1e300).is_err());
    assert_eq!(disturbance(0.0, 0), 1.0);
}
