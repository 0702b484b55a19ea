//! The actuator's transport delay: a bounded history of the torque commands.
//!
//! Commands are zero-order held and right-continuous: the command in force at tick `s` is the
//! one recorded at the latest `t_j <= s`; before the first recorded command it is the actuator's
//! rest torque `tau_<x>_0`. The plant asks for the command in force at `s - t_d`.
//!
//! Storage is allocated once, at construction (and when a snapshot is cloned or deserialized),
//! and never in a step: `VecDeque` only grows when full, and the plant refuses a step that would
//! make it full before it pushes. `clone_from` into a line of the same capacity allocates
//! nothing. The serialized form holds only the stored commands, not the unused capacity.

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

use crate::physics::{range, PlantError};

/// One recorded command: `u` (N m per axis) held from `tick` on.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Command {
    pub tick: i64,
    pub u: [f64; 3],
}

/// The command in force at some instant and when the next one takes over.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InForce {
    pub u: [f64; 3],
    /// Tick of the next recorded command, if any: the held value changes there.
    pub next_tick: Option<i64>,
}

/// Ring buffer of commands with a fixed capacity (`delay_capacity`).
///
/// Invariants ([`Self::check`]): ticks strictly increase; `entries.len() <= capacity`; the
/// allocation holds at least `capacity` entries. `Clone` and `Deserialize` are written to keep the
/// last one (a derived `Clone` of a `VecDeque` shrinks the allocation to the length, and a
/// restored FMU state would then allocate in its next step).
#[derive(Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "DelayLineRepr")]
pub struct ActuatorDelayLine {
    capacity: usize,
    initial: [f64; 3],
    entries: VecDeque<Command>,
}

/// The serialized form, identical in shape to [`ActuatorDelayLine`]; re-reserved on the way in.
/// Only what cannot be allocated is refused here: the decoder would drop any message, so the
/// invariants are judged by [`ActuatorDelayLine::check`], which names what is wrong.
#[derive(Deserialize)]
#[serde(rename = "ActuatorDelayLine")]
struct DelayLineRepr {
    capacity: usize,
    initial: [f64; 3],
    entries: VecDeque<Command>,
}

impl TryFrom<DelayLineRepr> for ActuatorDelayLine {
    type Error = String;

    fn try_from(r: DelayLineRepr) -> Result<Self, String> {
        let mut entries = r.entries;
        let max = range::DELAY_CAPACITY.1 as usize;
        if r.capacity > max {
            return Err(format!(
                "delay line of {} entries (at most {max})",
                r.capacity
            ));
        }
        let more = r.capacity.saturating_sub(entries.len());
        entries.try_reserve_exact(more).map_err(|_| {
            format!(
                "cannot allocate the delay line (delay_capacity = {})",
                r.capacity
            )
        })?;
        Ok(ActuatorDelayLine {
            capacity: r.capacity,
            initial: r.initial,
            entries,
        })
    }
}

impl Clone for ActuatorDelayLine {
    fn clone(&self) -> Self {
        let mut entries = VecDeque::with_capacity(self.capacity);
        entries.extend(self.entries.iter().copied());
        ActuatorDelayLine {
            capacity: self.capacity,
            initial: self.initial,
            entries,
        }
    }

    fn clone_from(&mut self, source: &Self) {
        // Reuses this allocation when it is large enough (a master restoring a snapshot into
        // the same instance over and over).
        self.capacity = source.capacity;
        self.initial = source.initial;
        self.entries.clear();
        self.entries.reserve_exact(source.capacity);
        self.entries.extend(source.entries.iter().copied());
    }
}

impl ActuatorDelayLine {
    /// An empty history with room for `capacity` commands; `initial` is the command in force
    /// before the first one (the actuator at rest).
    pub fn new(capacity: usize, initial: [f64; 3]) -> Result<Self, PlantError> {
        let (min, max) = range::DELAY_CAPACITY;
        if !(min as usize..=max as usize).contains(&capacity) {
            return Err(PlantError::InvalidParameter {
                name: "delay_capacity",
                value: capacity as f64,
                min: min.into(),
                max: max.into(),
            });
        }
        let mut entries = VecDeque::new();
        entries
            .try_reserve_exact(capacity)
            .map_err(|_| PlantError::DelayLineAllocation { capacity })?;
        Ok(ActuatorDelayLine {
            capacity,
            initial,
            entries,
        })
    }

    /// Whether the invariants hold, for a line that may come from foreign bytes: `capacity`
    /// commands fit the allocation, at most `capacity` are stored, their ticks strictly increase
    /// and are not after `now`, and every command is finite. The error says what is wrong.
    pub fn check(&self, now: i64) -> Result<(), String> {
        if self.entries.len() > self.capacity || self.entries.capacity() < self.capacity {
            return Err(format!(
                "the delay line holds {} commands for delay_capacity = {}",
                self.entries.len(),
                self.capacity
            ));
        }
        let increasing = self
            .entries
            .iter()
            .zip(self.entries.iter().skip(1))
            .all(|(a, b)| a.tick < b.tick);
        if !increasing {
            return Err("the delay line's command times do not increase".into());
        }
        if self.entries.back().is_some_and(|c| c.tick > now) {
            return Err("the delay line holds a command recorded after the plant's time".into());
        }
        let finite = |u: &[f64; 3]| u.iter().all(|x| x.is_finite());
        if !finite(&self.initial) || !self.entries.iter().all(|c| finite(&c.u)) {
            return Err("the delay line holds a non-finite command".into());
        }
        Ok(())
    }

    /// `delay_capacity`: how many commands the line can hold.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// How many commands are stored now.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The command in force before the first recorded one (`tau_<x>_0`).
    pub fn initial(&self) -> [f64; 3] {
        self.initial
    }

    /// The stored commands, oldest first.
    pub fn iter(&self) -> impl Iterator<Item = &Command> + '_ {
        self.entries.iter()
    }

    /// The command in force at tick `s` (right-continuous), from the stored history only.
    pub fn command_at(&self, s: i64) -> [f64; 3] {
        let i = self.entries.partition_point(|c| c.tick <= s);
        if i == 0 {
            self.initial
        } else {
            self.entries[i - 1].u
        }
    }

    /// Number of stored entries that `pending` shadows: a command recorded again at the same
    /// tick replaces the earlier one (it was held for zero time).
    fn effective_len(&self, pending: &Command) -> usize {
        match self.entries.back() {
            Some(last) if last.tick == pending.tick => self.entries.len() - 1,
            _ => self.entries.len(),
        }
    }

    /// The command in force at `s` in the history extended by `pending` (whose tick is not
    /// older than any stored one), and the tick where the next command takes over.
    pub(crate) fn in_force(&self, s: i64, pending: &Command) -> InForce {
        if pending.tick <= s {
            return InForce {
                u: pending.u,
                next_tick: None,
            };
        }
        let n = self.effective_len(pending);
        // A shadowed entry has the pending tick, > s, so it is never counted here.
        let i = self.entries.partition_point(|c| c.tick <= s);
        let next_tick = if i < n {
            self.entries[i].tick
        } else {
            pending.tick
        };
        let u = if i == 0 {
            self.initial
        } else {
            self.entries[i - 1].u
        };
        InForce {
            u,
            next_tick: Some(next_tick),
        }
    }

    /// Index, in the history extended by `pending`, of the command in force at `s` (0 when the
    /// initial command is in force): everything before it is no longer needed.
    fn first_needed(&self, s: i64, pending: &Command) -> usize {
        let n = self.effective_len(pending);
        if pending.tick <= s {
            return n;
        }
        self.entries
            .partition_point(|c| c.tick <= s)
            .saturating_sub(1)
    }

    /// How many commands of the history extended by `pending` start to be held strictly between
    /// `s0` and `s1`: the breakpoints of the delayed command over a step, two binary searches.
    pub(crate) fn changes_between(&self, s0: i64, s1: i64, pending: &Command) -> usize {
        let n = self.effective_len(pending);
        let first = self.entries.partition_point(|c| c.tick <= s0);
        let end = self.entries.partition_point(|c| c.tick < s1).min(n);
        end.saturating_sub(first) + usize::from(s0 < pending.tick && pending.tick < s1)
    }

    /// How many commands the history extended by `pending` must hold to answer every query at
    /// `s` or later.
    pub(crate) fn needed(&self, s: i64, pending: &Command) -> usize {
        self.effective_len(pending) + 1 - self.first_needed(s, pending)
    }

    /// Records `pending` and drops what no query at `s_end` or later needs. The caller has
    /// checked `needed(s, pending) <= capacity` for some `s <= s_end`, so this never allocates.
    pub(crate) fn commit(&mut self, pending: Command, s_end: i64) {
        let n = self.effective_len(&pending);
        let shadowed = n < self.entries.len();
        // first_needed <= n, so a shadowed last entry survives the drain; then replace it.
        self.entries.drain(..self.first_needed(s_end, &pending));
        if shadowed {
            self.entries.pop_back();
        }
        debug_assert!(self.entries.len() < self.capacity);
        self.entries.push_back(pending);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const U1: [f64; 3] = [1.0, 2.0, 3.0];
    const U2: [f64; 3] = [-1.0, -2.0, -3.0];
    const U3: [f64; 3] = [5.0, 6.0, 7.0];
    const REST: [f64; 3] = [0.1, 0.2, 0.3];

    fn cmd(tick: i64, u: [f64; 3]) -> Command {
        Command { tick, u }
    }

    #[test]
    fn before_the_first_command_the_rest_torque_is_in_force() {
        let mut d = ActuatorDelayLine::new(4, REST).unwrap();
        assert_eq!(d.command_at(-5), REST);
        d.commit(cmd(10, U1), -100);
        assert_eq!(d.command_at(9), REST);
        assert_eq!(d.command_at(10), U1, "right-continuous");
        assert_eq!(d.command_at(1_000), U1);
        let f = d.in_force(9, &cmd(20, U2));
        assert_eq!(
            f,
            InForce {
                u: REST,
                next_tick: Some(10)
            }
        );
    }

    #[test]
    fn in_force_sees_the_pending_command_and_the_next_change() {
        let mut d = ActuatorDelayLine::new(8, REST).unwrap();
        d.commit(cmd(0, U1), -10);
        d.commit(cmd(10, U2), -10);
        let p = cmd(20, U3);
        assert_eq!(
            d.in_force(5, &p),
            InForce {
                u: U1,
                next_tick: Some(10)
            }
        );
        assert_eq!(
            d.in_force(10, &p),
            InForce {
                u: U2,
                next_tick: Some(20)
            }
        );
        assert_eq!(
            d.in_force(19, &p),
            InForce {
                u: U2,
                next_tick: Some(20)
            }
        );
        assert_eq!(
            d.in_force(20, &p),
            InForce {
                u: U3,
                next_tick: None
            }
        );
        // A pending command at the tick of the last stored one replaces it.
        let q = cmd(10, U3);
        assert_eq!(
            d.in_force(9, &q),
            InForce {
                u: U1,
                next_tick: Some(10)
            }
        );
        assert_eq!(
            d.in_force(10, &q),
            InForce {
                u: U3,
                next_tick: None
            }
        );
    }

    #[test]
    fn needed_counts_the_command_in_force_and_everything_after() {
        let mut d = ActuatorDelayLine::new(8, REST).unwrap();
        for k in 0..5 {
            d.commit(cmd(10 * k, U1), -1);
        }
        assert_eq!(d.len(), 5);
        // At s = 25 the command of tick 20 is in force: ticks 20, 30, 40 and the pending 50.
        assert_eq!(d.needed(25, &cmd(50, U2)), 4);
        assert_eq!(d.needed(20, &cmd(50, U2)), 4);
        assert_eq!(d.needed(19, &cmd(50, U2)), 5);
        // Before every command: all of them (the rest torque needs no slot).
        assert_eq!(d.needed(-1, &cmd(50, U2)), 6);
        // No delay: only the pending one.
        assert_eq!(d.needed(50, &cmd(50, U2)), 1);
        // Replacement at tick 40 does not count twice.
        assert_eq!(d.needed(25, &cmd(40, U2)), 3);
    }

    #[test]
    fn commit_prunes_and_replaces_without_growing() {
        let mut d = ActuatorDelayLine::new(3, REST).unwrap();
        let cap = d.entries.capacity();
        d.commit(cmd(0, U1), -10);
        d.commit(cmd(10, U2), -10);
        d.commit(cmd(20, U3), 15); // tick 0 is no longer needed at s >= 15
        assert_eq!(d.iter().map(|c| c.tick).collect::<Vec<_>>(), vec![10, 20]);
        d.commit(cmd(20, U1), 15); // same tick: replaced
        assert_eq!(d.iter().map(|c| c.tick).collect::<Vec<_>>(), vec![10, 20]);
        assert_eq!(d.command_at(20), U1);
        d.commit(cmd(30, U2), 30); // the pending one is in force: everything else goes
        assert_eq!(d.iter().map(|c| c.tick).collect::<Vec<_>>(), vec![30]);
        for k in 4..100 {
            assert!(d.needed(10 * k - 15, &cmd(10 * k, U1)) <= 3);
            d.commit(cmd(10 * k, U1), 10 * k - 15);
        }
        assert_eq!(d.entries.capacity(), cap, "the ring never reallocates");
    }

    #[test]
    fn clone_and_deserialized_form_keep_the_full_allocation() {
        let mut d = ActuatorDelayLine::new(1000, REST).unwrap();
        d.commit(cmd(0, U1), -1);
        let c = d.clone();
        assert_eq!(c, d);
        assert!(c.entries.capacity() >= 1000);
        let mut e = ActuatorDelayLine::new(1, REST).unwrap();
        e.clone_from(&d);
        assert_eq!(e, d);
        assert!(e.entries.capacity() >= 1000);
        let r = DelayLineRepr {
            capacity: 1000,
            initial: REST,
            entries: d.entries.clone(),
        };
        let back = ActuatorDelayLine::try_from(r).unwrap();
        assert_eq!(back, d);
        assert!(back.entries.capacity() >= 1000);
        let huge = DelayLineRepr {
            capacity: usize::MAX,
            initial: REST,
            entries: VecDeque::new(),
        };
        assert!(ActuatorDelayLine::try_from(huge).is_err());
    }

    #[test]
    fn check_names_what_is_wrong_with_a_foreign_line() {
        let line = |capacity, entries: Vec<Command>| {
            ActuatorDelayLine::try_from(DelayLineRepr {
                capacity,
                initial: REST,
                entries: VecDeque::from(entries),
            })
            .unwrap()
        };
        assert_eq!(line(3, vec![cmd(0, U1), cmd(5, U2)]).check(5), Ok(()));
        let cases = [
            (
                line(1, vec![cmd(0, U1), cmd(1, U1)]),
                "2 commands for delay_capacity = 1",
            ),
            (
                line(3, vec![cmd(5, U1), cmd(5, U2)]),
                "times do not increase",
            ),
            (
                line(3, vec![cmd(0, U1), cmd(9, U2)]),
                "after the plant's time",
            ),
            (
                line(3, vec![cmd(0, [0.0, f64::NAN, 0.0])]),
                "non-finite command",
            ),
        ];
        for (l, what) in cases {
            let e = l.check(5).unwrap_err();
            assert!(e.contains(what), "{e}");
        }
    }

    #[test]
    fn changes_between_counts_the_breakpoints_strictly_inside() {
        let mut d = ActuatorDelayLine::new(8, REST).unwrap();
        for k in 0..5 {
            d.commit(cmd(10 * k, U1), -1);
        }
        let p = cmd(50, U2);
        assert_eq!(d.changes_between(0, 40, &p), 3, "10, 20, 30");
        assert_eq!(d.changes_between(-1, 41, &p), 5);
        assert_eq!(d.changes_between(35, 60, &p), 2, "40 and the pending 50");
        assert_eq!(d.changes_between(35, 50, &p), 1);
        // A pending command at the last stored tick replaces it: counted once.
        assert_eq!(d.changes_between(35, 60, &cmd(40, U2)), 1);
    }

    #[test]
    fn capacity_outside_its_range_is_refused_by_name() {
        for capacity in [0, 1_000_001] {
            let e = ActuatorDelayLine::new(capacity, REST).unwrap_err();
            assert!(e.to_string().contains("delay_capacity"), "{e}");
        }
    }
}
