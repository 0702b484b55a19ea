//! The binary output: a NumPy `.npy` file holding one structured array, one record per
//! communication point, fields `time` and `COMPONENT.VARIABLE`, each a little-endian f64.
//! `numpy.load` reads it without parsing text, which makes it the format of studies that run
//! thousands of cases; the values are the same doubles the CSV spells out.
//!
//! Written by hand: the format is a magic string, a header that is a Python dict literal, and
//! the raw records (numpy.org, "NEP 1 — A simple file format for NumPy arrays"); a crate would
//! bring an array type this recorder has no use for. The record count is known only at the
//! end, so the header reserves room for it and is written again by [`NpyRecorder::finish`].

use std::io::{self, Seek, SeekFrom, Write};

use crate::master::{Recorder, Slot, Values};

/// Room for the record count in the header: any u64 in decimal.
const COUNT_WIDTH: usize = 20;

/// Writes one record per communication point to `out`, then the final header on `finish`.
pub struct NpyRecorder<W: Write + Seek> {
    out: W,
    slots: Vec<Slot>,
    names: Vec<String>,
    rows: u64,
    record: Vec<u8>,
}

impl<W: Write + Seek> NpyRecorder<W> {
    /// Writes a header for `columns` (name and slot, as `Simulation::recorded` gives them).
    pub fn new(mut out: W, columns: &[(String, Slot)]) -> io::Result<NpyRecorder<W>> {
        let names: Vec<String> = std::iter::once("time".to_string())
            .chain(columns.iter().map(|(n, _)| n.clone()))
            .collect();
        out.write_all(&header(&names, 0))?;
        Ok(NpyRecorder {
            out,
            slots: columns.iter().map(|(_, s)| *s).collect(),
            rows: 0,
            record: Vec::with_capacity(8 * names.len()),
            names,
        })
    }

    /// Writes the header with the number of records written and returns the writer.
    pub fn finish(mut self) -> io::Result<W> {
        self.out.flush()?;
        self.out.seek(SeekFrom::Start(0))?;
        self.out.write_all(&header(&self.names, self.rows))?;
        self.out.seek(SeekFrom::End(0))?;
        self.out.flush()?;
        Ok(self.out)
    }
}

impl<W: Write + Seek> Recorder for NpyRecorder<W> {
    fn row(&mut self, time: f64, values: &Values) -> io::Result<()> {
        // The record buffer was sized for every field: this clears and refills, no allocation.
        self.record.clear();
        self.record.extend_from_slice(&time.to_le_bytes());
        for &slot in &self.slots {
            self.record
                .extend_from_slice(&values.get(slot).to_le_bytes());
        }
        self.out.write_all(&self.record)?;
        self.rows += 1;
        Ok(())
    }
}

/// The magic string, the version, the header length and the header dict, padded with spaces
/// so that the data starts at a multiple of 64 bytes; its length does not depend on `rows`.
fn header(names: &[String], rows: u64) -> Vec<u8> {
    let fields: Vec<String> = names
        .iter()
        .map(|n| format!("({}, '<f8')", python_str(n)))
        .collect();
    let count = format!("{rows}");
    let dict = format!(
        "{{'descr': [{}], 'fortran_order': False, 'shape': ({count},), }}{}",
        fields.join(", "),
        " ".repeat(COUNT_WIDTH - count.len()),
    );
    // Version 1.0 holds latin-1 headers up to 64 KiB; version 3.0 any UTF-8 of any length.
    let ascii = dict.is_ascii();
    let (version, len_bytes) = if ascii && dict.len() < 65_000 {
        (1u8, 2)
    } else {
        (3u8, 4)
    };
    let fixed = 6 + 2 + len_bytes;
    let padded = (fixed + dict.len() + 1).div_ceil(64) * 64;
    let header_len = padded - fixed;
    let mut out = Vec::with_capacity(padded);
    out.extend_from_slice(b"\x93NUMPY");
    out.extend_from_slice(&[version, 0]);
    if len_bytes == 2 {
        out.extend_from_slice(&(header_len as u16).to_le_bytes());
    } else {
        out.extend_from_slice(&(header_len as u32).to_le_bytes());
    }
    out.extend_from_slice(dict.as_bytes());
    out.resize(padded - 1, b' ');
    out.push(b'\n');
    out
}

/// `s` as a Python string literal.
fn python_str(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('\'');
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '\'' => out.push_str("\\'"),
            c if c.is_control() => out.push_str(&format!("\\x{:02x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('\'');
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model_description::Storage;

    fn slot(index: usize) -> Slot {
        Slot {
            storage: Storage::Real,
            index,
        }
    }

    #[test]
    fn header_is_aligned_and_keeps_its_length_whatever_the_count() {
        let names = vec!["time".to_string(), "plant.phi".to_string()];
        let empty = header(&names, 0);
        let full = header(&names, u64::MAX);
        assert_eq!(empty.len(), full.len());
        assert_eq!(empty.len() % 64, 0);
        assert_eq!(&empty[..8], b"\x93NUMPY\x01\x00");
        assert_eq!(*empty.last().unwrap(), b'\n');
        let text = String::from_utf8(full[10..].to_vec()).unwrap();
        assert!(text.contains("'shape': (18446744073709551615,)"), "{text}");
        assert!(text.contains("('plant.phi', '<f8')"), "{text}");
    }

    #[test]
    fn names_are_escaped_and_non_ascii_names_take_version_3() {
        assert_eq!(python_str(r"a'b\c"), r"'a\'b\\c'");
        let h = header(&["time".into(), "plant.\u{3c6}".into()], 3);
        assert_eq!(&h[6..8], &[3, 0]);
        let len = u32::from_le_bytes(h[8..12].try_into().unwrap()) as usize;
        assert_eq!(12 + len, h.len());
    }

    #[test]
    fn records_follow_the_header_and_the_count_is_rewritten() {
        let values = Values {
            reals: vec![1.5, -2.0],
            integers: vec![],
            booleans: vec![],
        };
        let columns = vec![("a.x".to_string(), slot(1)), ("a.y".to_string(), slot(0))];
        let mut rec = NpyRecorder::new(io::Cursor::new(Vec::new()), &columns).unwrap();
        rec.row(0.0, &values).unwrap();
        rec.row(0.25, &values).unwrap();
        let bytes = rec.finish().unwrap().into_inner();
        let data_start = header(&["time".into(), "a.x".into(), "a.y".into()], 2).len();
        assert_eq!(bytes.len(), data_start + 2 * 3 * 8);
        let text = String::from_utf8_lossy(&bytes[..data_start]);
        assert!(text.contains("'shape': (2,)"), "{text}");
        let at = |i: usize| {
            f64::from_le_bytes(
                bytes[data_start + 8 * i..data_start + 8 * i + 8]
                    .try_into()
                    .unwrap(),
            )
        };
        assert_eq!(
            [at(0), at(1), at(2), at(3), at(4), at(5)],
            [0.0, -2.0, 1.5, 0.25, -2.0, 1.5]
        );
    }
}
