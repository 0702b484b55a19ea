//! The transport delay of the rotor commands: a bounded, preallocated history of the commands
//! `[F, u_x, u_y, u_z]` set at the communication points.
//!
//! Commands are held from their tick on (zero-order hold, right-continuous); before the first
//! one the rest command is in force. A step works on the history *extended* by the command set
//! at its start (the "pending" one, whose tick is not older than any stored one; at the tick of
//! the last stored command it replaces it), and only a step that completes commits it, so a
//! refused step changes nothing. The storage is reserved once (`delay_capacity` entries) and a
//! step that would need more is refused before it pushes, so no step allocates.

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

/// What the rotors are asked for: collective thrust (N) and torques (N m).
pub type Command = [f64; 4];

/// One stored command and the tick it is held from.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Held {
    pub tick: i64,
    pub command: Command,
}

/// Largest `delay_capacity`: t_d = 1 s at 1 us steps, 40 MB of commands.
pub const MAX_CAPACITY: usize = 1_000_000;

#[derive(Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "StoredHistory")]
pub struct CommandHistory {
    capacity: usize,
    rest: Command,
    held: VecDeque<Held>,
}

/// The serialized shape; decoding re-reserves the full capacity.
#[derive(Deserialize)]
struct StoredHistory {
    capacity: usize,
    rest: Command,
    held: VecDeque<Held>,
}

impl TryFrom<StoredHistory> for CommandHistory {
    type Error = String;

    fn try_from(s: StoredHistory) -> Result<Self, String> {
        let mut h = CommandHistory::with_capacity(s.capacity, s.rest)?;
        if s.held.len() > s.capacity {
            return Err(format!(
                "the command history holds {} commands for delay_capacity = {}",
                s.held.len(),
                s.capacity
            ));
        }
        h.held.extend(s.held);
        Ok(h)
    }
}

impl Clone for CommandHistory {
    fn clone(&self) -> Self {
        let mut held = VecDeque::with_capacity(self.capacity);
        held.extend(self.held.iter().copied());
        CommandHistory {
            capacity: self.capacity,
            rest: self.rest,
            held,
        }
    }

    /// Reuses the allocation when it is large enough: restoring a snapshot of the same
    /// `delay_capacity` allocates nothing.
    fn clone_from(&mut self, src: &Self) {
        self.capacity = src.capacity;
        self.rest = src.rest;
        self.held.clear();
        self.held.reserve_exact(src.capacity);
        self.held.extend(src.held.iter().copied());
    }
}

/// The command in force at an instant and the tick at which the next one takes over.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InForce {
    pub command: Command,
    pub next_tick: Option<i64>,
}

impl CommandHistory {
    /// Room for `capacity` commands (1 ..= [`MAX_CAPACITY`]); `rest` is in force before the
    /// first one.
    pub fn with_capacity(capacity: usize, rest: Command) -> Result<Self, String> {
        if !(1..=MAX_CAPACITY).contains(&capacity) {
            return Err(format!(
                "delay_capacity = {capacity} is outside its range 1 to {MAX_CAPACITY}"
            ));
        }
        let mut held = VecDeque::new();
        held.try_reserve_exact(capacity).map_err(|_| {
            format!("cannot allocate the command history for delay_capacity = {capacity}")
        })?;
        Ok(CommandHistory {
            capacity,
            rest,
            held,
        })
    }

    pub fn capacity(&self) -> usize {
        self.capacity
    }

    pub fn rest(&self) -> Command {
        self.rest
    }

    /// Stored commands not replaced by `pending`.
    fn kept(&self, pending: &Held) -> usize {
        let n = self.held.len();
        match self.held.back() {
            Some(last) if last.tick == pending.tick => n - 1,
            _ => n,
        }
    }

    /// How many commands of the extended history start at or before `s`.
    fn started_by(&self, s: i64, pending: &Held) -> usize {
        let stored = self.held.partition_point(|h| h.tick <= s);
        stored.min(self.kept(pending)) + usize::from(pending.tick <= s)
    }

    /// The `i`-th command of the extended history.
    fn extended(&self, i: usize, pending: &Held) -> Held {
        if i < self.kept(pending) {
            self.held[i]
        } else {
            *pending
        }
    }

    /// The command in force at `s` and when the next one starts.
    pub fn in_force(&self, s: i64, pending: &Held) -> InForce {
        let started = self.started_by(s, pending);
        let total = self.kept(pending) + 1;
        InForce {
            command: match started {
                0 => self.rest,
                k => self.extended(k - 1, pending).command,
            },
            next_tick: (started < total).then(|| self.extended(started, pending).tick),
        }
    }

    /// How many commands must be stored for every query at `s` or later: the one in force at
    /// `s` and all after it.
    pub fn needed(&self, s: i64, pending: &Held) -> usize {
        let total = self.kept(pending) + 1;
        total - self.started_by(s, pending).saturating_sub(1)
    }

    /// How many commands of the extended history start strictly between `s0` and `s1`: the
    /// instants inside a step where the delayed command changes.
    pub fn changes_between(&self, s0: i64, s1: i64, pending: &Held) -> usize {
        let before_end = self.started_by(s1 - 1, pending);
        before_end.saturating_sub(self.started_by(s0, pending))
    }

    /// Stores `pending` and forgets what no query at `s_end` or later needs. The caller checked
    /// `needed(s, pending) <= capacity` for some `s <= s_end`, so this never allocates.
    pub fn commit(&mut self, pending: Held, s_end: i64) {
        let drop = self.started_by(s_end, &pending).saturating_sub(1);
        let kept = self.kept(&pending);
        self.held.truncate(kept);
        self.held.drain(..drop.min(kept));
        self.held.push_back(pending);
    }

    /// Whether a history that may come from foreign bytes is one a run could have left at
    /// `now`: ticks strictly increasing and not after `now`, every command finite.
    pub fn check(&self, now: i64) -> Result<(), String> {
        if self.held.len() > self.capacity || self.held.capacity() < self.capacity {
            return Err("the command history does not fit delay_capacity".into());
        }
        let mut ticks = self.held.iter().map(|h| h.tick);
        if let Some(first) = ticks.next() {
            let mut prev = first;
            for t in ticks {
                if t <= prev {
                    return Err("the command history's times do not increase".into());
                }
                prev = t;
            }
            if prev > now {
                return Err(
                    "the command history holds a command set after the plant's time".into(),
                );
            }
        }
        let finite = |c: &Command| c.iter().all(|x| x.is_finite());
        if !finite(&self.rest) || !self.held.iter().all(|h| finite(&h.command)) {
            return Err("the command history holds a non-finite command".into());
        }
        Ok(())
    }

    #[cfg(test)]
    fn ticks(&self) -> Vec<i64> {
        self.held.iter().map(|h| h.tick).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const REST: Command = [9.0, 0.0, 0.0, 0.0];

    fn at(tick: i64, v: f64) -> Held {
        Held {
            tick,
            command: [v; 4],
        }
    }

    #[test]
    fn in_force_is_right_continuous_and_sees_the_pending_command() {
        let mut h = CommandHistory::with_capacity(4, REST).unwrap();
        let p = at(0, 1.0);
        assert_eq!(h.in_force(-1, &p).command, REST);
        assert_eq!(h.in_force(-1, &p).next_tick, Some(0));
        assert_eq!(h.in_force(0, &p).command, [1.0; 4]);
        assert_eq!(h.in_force(0, &p).next_tick, None);
        h.commit(p, -10);
        h.commit(at(10, 2.0), -10);
        let p = at(20, 3.0);
        assert_eq!(h.in_force(5, &p).command, [1.0; 4]);
        assert_eq!(h.in_force(5, &p).next_tick, Some(10));
        assert_eq!(h.in_force(10, &p).command, [2.0; 4]);
        assert_eq!(h.in_force(19, &p).next_tick, Some(20));
        // A command set again at the tick of the last stored one replaces it.
        let q = at(10, 7.0);
        assert_eq!(h.in_force(12, &q).command, [7.0; 4]);
        assert_eq!(h.in_force(5, &q).next_tick, Some(10));
    }

    #[test]
    fn needed_changes_and_commit_agree_and_never_grow_the_storage() {
        let mut h = CommandHistory::with_capacity(3, REST).unwrap();
        let reserved = h.held.capacity();
        for k in 0..3 {
            h.commit(at(10 * k, k as f64), -1);
        }
        assert_eq!(h.ticks(), vec![0, 10, 20]);
        let p = at(30, 3.0);
        // At s = 15 the command of tick 10 is in force: 10, 20 and the pending 30.
        assert_eq!(h.needed(15, &p), 3);
        assert_eq!(
            h.needed(-1, &p),
            4,
            "the rest command needs no slot, all four do"
        );
        assert_eq!(h.changes_between(0, 30, &p), 2, "10 and 20");
        assert_eq!(h.changes_between(5, 31, &p), 3);
        h.commit(p, 15);
        assert_eq!(h.ticks(), vec![10, 20, 30]);
        h.commit(at(30, 5.0), 15);
        assert_eq!(h.ticks(), vec![10, 20, 30], "replaced, not appended");
        assert_eq!(h.in_force(30, &at(40, 0.0)).command, [5.0; 4]);
        for k in 4..200 {
            let p = at(10 * k, 1.0);
            assert!(h.needed(10 * k - 15, &p) <= 3);
            h.commit(p, 10 * k - 15);
        }
        assert_eq!(h.held.capacity(), reserved, "the ring never reallocates");
    }

    #[test]
    fn clones_and_decoded_histories_keep_the_full_reservation() {
        let mut h = CommandHistory::with_capacity(500, REST).unwrap();
        h.commit(at(0, 1.0), -1);
        let c = h.clone();
        assert_eq!(c, h);
        assert!(c.held.capacity() >= 500);
        let mut small = CommandHistory::with_capacity(1, REST).unwrap();
        small.clone_from(&h);
        assert!(small == h && small.held.capacity() >= 500);
        let bytes = postcard::to_allocvec(&h).unwrap();
        let back: CommandHistory = postcard::from_bytes(&bytes).unwrap();
        assert!(back == h && back.held.capacity() >= 500);
        assert!(CommandHistory::with_capacity(MAX_CAPACITY + 1, REST).is_err());
    }

    #[test]
    fn check_names_what_is_wrong() {
        let mut h = CommandHistory::with_capacity(3, REST).unwrap();
        h.commit(at(0, 1.0), -1);
        h.commit(at(5, 1.0), -1);
        assert_eq!(h.check(5), Ok(()));
        assert!(h.check(4).unwrap_err().contains("after the plant's time"));
        h.held[1].tick = 0;
        assert!(h.check(5).unwrap_err().contains("do not increase"));
        h.held[1] = at(5, f64::NAN);
        assert!(h.check(5).unwrap_err().contains("non-finite"));
    }
}
