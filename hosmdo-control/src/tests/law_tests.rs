//! The laws: with exact disturbances the proposed law gives e' = A1 e (eigenvalues -k1,
//! -k2, -k3 - 1/T_a); the reduced law is the proposed one at T_a = 0, f3 = 0.

use crate::laws::{
    proposed_law, reduced_law, AxisReference, ChannelState, DisturbanceEstimates, FeedbackGains,
};

/// One channel with time-varying exogenous disturbances and reference (analytic derivatives).
struct Channel {
    gains: FeedbackGains,
    j: f64,
    t_a: f64,
}

fn disturbances(t: f64) -> DisturbanceEstimates {
    DisturbanceEstimates {
        f1: 0.3 * (1.3 * t).sin(),
        f1_d1: 0.39 * (1.3 * t).cos(),
        f1_d2: -0.507 * (1.3 * t).sin(),
        f2: 0.05 + 0.02 * (0.7 * t).cos(),
        f2_d1: -0.014 * (0.7 * t).sin(),
        f3: -0.04 * (2.1 * t).sin(),
    }
}

fn reference(t: f64) -> AxisReference {
    let a = 0.5;
    let w = 0.628;
    AxisReference {
        angle: a * (w * t).sin(),
        d1: a * w * (w * t).cos(),
        d2: -a * w * w * (w * t).sin(),
        d3: -a * w * w * w * (w * t).cos(),
    }
}

impl Channel {
    fn law(&self, x: [f64; 3], t: f64, proposed: bool) -> ([f64; 3], f64) {
        let state = ChannelState {
            angle: x[0],
            rate: x[1],
            torque: x[2],
        };
        let out = if proposed {
            proposed_law(
                &self.gains,
                self.j,
                self.t_a,
                &reference(t),
                &state,
                &disturbances(t),
            )
        } else {
            reduced_law(&self.gains, self.j, &reference(t), &state, &disturbances(t))
        };
        ([out.e1, out.e2, out.e3], out.command)
    }

    /// Eq. (12) closed by the law with the exact f1, f2, f3.
    fn field(&self, x: [f64; 3], t: f64, proposed: bool) -> [f64; 3] {
        let d = disturbances(t);
        let (_, u) = self.law(x, t, proposed);
        [
            x[1] + d.f1,
            (x[2] + d.f2) / self.j,
            (-x[2] + u + d.f3) / self.t_a,
        ]
    }

    fn errors(&self, x: [f64; 3], t: f64, proposed: bool) -> [f64; 3] {
        self.law(x, t, proposed).0
    }

    /// de/dt along the closed loop by central differences (e is affine in x, smooth in t).
    fn error_rate(&self, x: [f64; 3], t: f64, proposed: bool) -> [f64; 3] {
        let d = 1e-5;
        let v = self.field(x, t, proposed);
        let ahead = self.errors(
            [x[0] + d * v[0], x[1] + d * v[1], x[2] + d * v[2]],
            t + d,
            proposed,
        );
        let behind = self.errors(
            [x[0] - d * v[0], x[1] - d * v[1], x[2] - d * v[2]],
            t - d,
            proposed,
        );
        [0, 1, 2].map(|i| (ahead[i] - behind[i]) / (2.0 * d))
    }

    /// The matrix A with de/dt = A e + r(t), from three perturbations of the state.
    fn error_jacobian(&self, x: [f64; 3], t: f64, proposed: bool) -> [[f64; 3]; 3] {
        let base_e = self.errors(x, t, proposed);
        let base_r = self.error_rate(x, t, proposed);
        let mut de = [[0.0; 3]; 3]; // columns
        let mut dr = [[0.0; 3]; 3];
        for k in 0..3 {
            let mut xp = x;
            xp[k] += 1e-3;
            let e = self.errors(xp, t, proposed);
            let r = self.error_rate(xp, t, proposed);
            for i in 0..3 {
                de[k][i] = e[i] - base_e[i];
                dr[k][i] = r[i] - base_r[i];
            }
        }
        // A = DR DE^-1, columns as vectors.
        let m = |c: &[[f64; 3]; 3], i: usize, k: usize| c[k][i];
        let det = |c: &[[f64; 3]; 3]| {
            m(c, 0, 0) * (m(c, 1, 1) * m(c, 2, 2) - m(c, 1, 2) * m(c, 2, 1))
                - m(c, 0, 1) * (m(c, 1, 0) * m(c, 2, 2) - m(c, 1, 2) * m(c, 2, 0))
                + m(c, 0, 2) * (m(c, 1, 0) * m(c, 2, 1) - m(c, 1, 1) * m(c, 2, 0))
        };
        let d = det(&de);
        let mut inv = [[0.0; 3]; 3]; // inv[i][k] of DE (row i, col k)
        for i in 0..3 {
            for k in 0..3 {
                let (r1, r2) = ((k + 1) % 3, (k + 2) % 3);
                let (c1, c2) = ((i + 1) % 3, (i + 2) % 3);
                inv[i][k] = (m(&de, r1, c1) * m(&de, r2, c2) - m(&de, r1, c2) * m(&de, r2, c1)) / d;
            }
        }
        let mut a = [[0.0; 3]; 3];
        for (i, row) in a.iter_mut().enumerate() {
            for (k, entry) in row.iter_mut().enumerate() {
                *entry = (0..3).map(|l| m(&dr, i, l) * inv[l][k]).sum();
            }
        }
        a
    }
}

/// Characteristic polynomial s^3 + c2 s^2 + c1 s + c0 of a 3x3 matrix.
fn characteristic(a: &[[f64; 3]; 3]) -> [f64; 3] {
    let trace = a[0][0] + a[1][1] + a[2][2];
    let minors = a[0][0] * a[1][1] - a[0][1] * a[1][0] + a[0][0] * a[2][2] - a[0][2] * a[2][0]
        + a[1][1] * a[2][2]
        - a[1][2] * a[2][1];
    let det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    [-det, minors, -trace]
}

/// (s - r0)(s - r1)(s - r2) as [c0, c1, c2].
fn from_roots(r: [f64; 3]) -> [f64; 3] {
    [
        -r[0] * r[1] * r[2],
        r[0] * r[1] + r[0] * r[2] + r[1] * r[2],
        -(r[0] + r[1] + r[2]),
    ]
}

fn assert_close(a: f64, b: f64, rel: f64, what: &str) {
    assert!((a - b).abs() <= rel * (1.0 + b.abs()), "{what}: {a} vs {b}");
}

const CHANNELS: [Channel; 3] = [
    Channel {
        gains: FeedbackGains {
            k1: 2.0,
            k2: 8.0,
            k3: 10.0,
        },
        j: 0.1025,
        t_a: 0.1,
    },
    Channel {
        gains: FeedbackGains {
            k1: 0.7,
            k2: 3.0,
            k3: -2.5,
        },
        j: 0.5,
        t_a: 0.3,
    },
    Channel {
        gains: FeedbackGains {
            k1: 5.0,
            k2: 1.5,
            k3: 0.0,
        },
        j: 0.0859,
        t_a: 0.7,
    },
];

const STATES: [([f64; 3], f64); 3] = [
    ([0.1, -0.4, 0.02], 0.3),
    ([-0.7, 1.2, -0.3], 4.1),
    ([0.0, 0.05, 0.6], 17.5),
];

#[test]
fn proposed_law_gives_a1_error_dynamics() {
    for c in &CHANNELS {
        let FeedbackGains { k1, k2, k3 } = c.gains;
        let a1 = [
            [-k1, 1.0, 0.0],
            [0.0, -k2, 1.0 / c.j],
            [0.0, 0.0, -k3 - 1.0 / c.t_a],
        ];
        for &(x, t) in &STATES {
            // No forcing left: de/dt = A1 e exactly (the disturbances are all cancelled).
            let e = c.errors(x, t, true);
            let rate = c.error_rate(x, t, true);
            for i in 0..3 {
                let predicted: f64 = (0..3).map(|k| a1[i][k] * e[k]).sum();
                assert_close(rate[i], predicted, 1e-7, "e' = A1 e");
            }
            let a = c.error_jacobian(x, t, true);
            for i in 0..3 {
                for k in 0..3 {
                    assert_close(a[i][k], a1[i][k], 1e-6, "Jacobian entry");
                }
            }
            let poly = characteristic(&a);
            let expected = from_roots([-k1, -k2, -k3 - 1.0 / c.t_a]);
            for i in 0..3 {
                assert_close(poly[i], expected[i], 1e-6, "characteristic polynomial");
            }
        }
    }
}

#[test]
fn reduced_law_with_real_actuator_has_the_papers_a2() {
    // Eq. (43): |sI - A2| = s^3 + s^2/T_a + (k1 + k2) s / T_a + k1 k2 / T_a.
    for c in &CHANNELS {
        let FeedbackGains { k1, k2, .. } = c.gains;
        for &(x, t) in &STATES {
            let poly = characteristic(&c.error_jacobian(x, t, false));
            let expected = [k1 * k2 / c.t_a, (k1 + k2) / c.t_a, 1.0 / c.t_a];
            for i in 0..3 {
                assert_close(poly[i], expected[i], 1e-6, "Eq. (43)");
            }
        }
    }
}

#[test]
fn reduced_law_is_proposed_law_without_actuator() {
    for c in &CHANNELS {
        for &(x, t) in &STATES {
            let state = ChannelState {
                angle: x[0],
                rate: x[1],
                torque: x[2],
            };
            let mut d = disturbances(t);
            let reduced = reduced_law(&c.gains, c.j, &reference(t), &state, &d);
            // The reduced law ignores f3, f1'' and f2' ...
            d.f1_d2 = 123.0;
            d.f2_d1 = -7.0;
            d.f3 = 9.0;
            assert_eq!(
                reduced_law(&c.gains, c.j, &reference(t), &state, &d),
                reduced
            );
            // ... and equals the proposed law at T_a = 0, f3 = 0 (where x3d = u).
            d.f3 = 0.0;
            let proposed = proposed_law(&c.gains, c.j, 0.0, &reference(t), &state, &d);
            assert_eq!(proposed.e1, reduced.e1);
            assert_eq!(proposed.e2, reduced.e2);
            assert_close(proposed.command, reduced.command, 1e-14, "u");
            assert_close(proposed.e3, reduced.e3, 1e-14, "e3");
            assert!(
                reduced.command.abs() > 1e-3,
                "a trivial case proves nothing"
            );
        }
    }
}
