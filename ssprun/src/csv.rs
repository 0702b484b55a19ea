//! The CSV the run writes: `time,COMPONENT.VARIABLE,...`, one row per communication point,
//! numbers in Rust's shortest form that reads back to the same f64.

use std::io::{self, Write};

use crate::master::{Recorder, Slot, Values};

/// Writes one row per communication point to `out` (buffer it: rows are many and short).
pub struct CsvRecorder<W: Write> {
    out: W,
    slots: Vec<Slot>,
}

impl<W: Write> CsvRecorder<W> {
    /// Writes the header for `columns` (name and slot, as `Simulation::recorded` gives them).
    pub fn new(mut out: W, columns: &[(String, Slot)]) -> io::Result<CsvRecorder<W>> {
        out.write_all(b"time")?;
        for (name, _) in columns {
            write!(out, ",{name}")?;
        }
        out.write_all(b"\n")?;
        Ok(CsvRecorder {
            out,
            slots: columns.iter().map(|(_, s)| *s).collect(),
        })
    }

    /// Flushes and returns the writer.
    pub fn finish(mut self) -> io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }
}

impl<W: Write> Recorder for CsvRecorder<W> {
    fn row(&mut self, time: f64, values: &Values) -> io::Result<()> {
        write!(self.out, "{time}")?;
        for &slot in &self.slots {
            write!(self.out, ",{}", values.get(slot))?;
        }
        self.out.write_all(b"\n")
    }
}
