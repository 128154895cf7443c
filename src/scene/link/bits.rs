//! Share links: the bit stream (most significant bit first), Exp-Golomb and zigzag codes,
//! exact short decimals.

use super::*;

// ---- bit stream ---------------------------------------------------------------------------

#[derive(Default)]
pub(super) struct BitWriter {
    pub(super) bytes: Vec<u8>,
    /// Bits used in the last byte (0 = start a new byte).
    pub(super) used: u32,
}

impl BitWriter {
    pub(super) fn bit(&mut self, on: bool) {
        if self.used == 0 {
            self.bytes.push(0);
        }
        if on {
            if let Some(last) = self.bytes.last_mut() {
                *last |= 0x80 >> self.used;
            }
        }
        self.used = (self.used + 1) % 8;
    }

    /// The low `count` bits of `value`, most significant first.
    pub(super) fn bits(&mut self, value: u128, count: u32) {
        for i in (0..count.min(128)).rev() {
            self.bit((value >> i) & 1 == 1);
        }
    }

    /// Exp-Golomb code of order `k` (k ≤ 63).
    pub(super) fn exp_golomb(&mut self, value: u64, k: u32) {
        let w = value as u128 + (1u128 << k);
        let n = 128 - w.leading_zeros();
        for _ in 0..(n - 1 - k) {
            self.bit(false);
        }
        self.bits(w, n);
    }

    pub(super) fn signed(&mut self, value: i64, k: u32) {
        self.exp_golomb(zigzag(value), k);
    }

    /// An `f64` exactly: a short decimal when one is exact, else its raw bits.
    pub(super) fn decimal(&mut self, x: f64) {
        match short_decimal(x) {
            Some((e, m)) => {
                self.bits(e as u128, 4);
                self.signed(m, 4);
            }
            None => {
                self.bits(RAW_F64 as u128, 4);
                self.bits(x.to_bits() as u128, 64);
            }
        }
    }
}

/// The exponent code that marks a raw `f64`.
pub(super) const RAW_F64: u32 = 15;
pub(super) const POW10: [f64; 15] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14,
];
/// Mantissas stay exactly representable in an `f64`.
pub(super) const MAX_MANTISSA: f64 = 9_007_199_254_740_992.0; // 2^53

/// (e, m) with m / 10^e == x exactly, for the smallest e ≤ 14, if any.
pub(super) fn short_decimal(x: f64) -> Option<(u32, i64)> {
    if !x.is_finite() {
        return None;
    }
    for (e, p) in POW10.iter().enumerate() {
        let m = (x * p).round();
        if m.abs() < MAX_MANTISSA && m / p == x {
            return Some((e as u32, m as i64));
        }
    }
    None
}

pub(super) fn zigzag(v: i64) -> u64 {
    ((v << 1) ^ (v >> 63)) as u64
}

pub(super) fn unzigzag(u: u64) -> i64 {
    ((u >> 1) as i64) ^ -((u & 1) as i64)
}

/// Bits of an Exp-Golomb code of order k for `value`.
pub(super) fn exp_golomb_len(value: u64, k: u32) -> u64 {
    let w = value as u128 + (1u128 << k);
    let n = (128 - w.leading_zeros()) as u64;
    2 * n - 1 - k as u64
}

/// The order in 0..=40 that codes `values` in the fewest bits.
pub(super) fn best_order(values: impl Iterator<Item = u64> + Clone) -> u32 {
    (0..=40u32)
        .min_by_key(|&k| values.clone().map(|v| exp_golomb_len(v, k)).sum::<u64>())
        .unwrap_or(0)
}

pub(super) struct BitReader<'a> {
    pub(super) bytes: &'a [u8],
    pub(super) pos: usize,
}

impl BitReader<'_> {
    pub(super) fn bit(&mut self) -> Result<bool, Error> {
        let byte = self.bytes.get(self.pos / 8).ok_or_else(damaged)?;
        let on = byte & (0x80 >> (self.pos % 8)) != 0;
        self.pos += 1;
        Ok(on)
    }

    pub(super) fn bits(&mut self, count: u32) -> Result<u128, Error> {
        let mut v = 0u128;
        for _ in 0..count.min(128) {
            v = (v << 1) | self.bit()? as u128;
        }
        Ok(v)
    }

    pub(super) fn flag(&mut self) -> Result<bool, Error> {
        self.bit()
    }

    pub(super) fn exp_golomb(&mut self, k: u32) -> Result<u64, Error> {
        let mut zeros = 0u32;
        while !self.bit()? {
            zeros += 1;
            if zeros > 64 {
                return Err(damaged());
            }
        }
        // The leading 1 is read; n = zeros + 1 + k bits in all.
        let rest = zeros + k;
        let w = (1u128 << rest) | self.bits(rest)?;
        let v = w - (1u128 << k);
        u64::try_from(v).map_err(|_| damaged())
    }

    pub(super) fn signed(&mut self, k: u32) -> Result<i64, Error> {
        Ok(unzigzag(self.exp_golomb(k)?))
    }

    pub(super) fn usize(&mut self, k: u32, max: usize, what: &str) -> Result<usize, Error> {
        let v = self.exp_golomb(k)?;
        match usize::try_from(v) {
            Ok(v) if v <= max => Ok(v),
            _ => Err(Error::BadLink(format!(
                "{what} is {v}; it must be at most {max}"
            ))),
        }
    }

    pub(super) fn decimal(&mut self) -> Result<f64, Error> {
        let e = self.bits(4)? as u32;
        let x = if e == RAW_F64 {
            f64::from_bits(self.bits(64)? as u64)
        } else {
            let m = self.signed(4)?;
            let p = POW10.get(e as usize).ok_or_else(damaged)?;
            if (m as f64).abs() >= MAX_MANTISSA {
                return Err(damaged());
            }
            m as f64 / p
        };
        if x.is_finite() {
            Ok(x)
        } else {
            Err(Error::BadLink("a number in the link is not finite".into()))
        }
    }

    /// After the last field only zero padding to the byte boundary may remain.
    pub(super) fn finish(&mut self) -> Result<(), Error> {
        let total = self.bytes.len() * 8;
        if total - self.pos.min(total) >= 8 {
            return Err(Error::BadLink(
                "the link has extra data after the map".into(),
            ));
        }
        while self.pos < total {
            if self.bit()? {
                return Err(damaged());
            }
        }
        Ok(())
    }
}
