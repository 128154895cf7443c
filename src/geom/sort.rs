//! Sorting and sweeping helpers beside the kernel: one sort of (u64, u64) pairs for every
//! keyed or paired caller (each `sort_by` closure, and each element type, would be a whole
//! copy of a sort in the wasm) and the box sweep that finds overlapping pairs.

use super::Bbox;

/// Sort `v` stably by `key` in f64's total order (equal keys keep their order). One sort
/// serves every caller: each `sort_by` closure is a copy of the whole stable sort (~4 KB
/// of wasm); the keys are computed once, not at every comparison.
pub fn sort_by_f64_key<T>(v: &mut [T], key: impl Fn(&T) -> f64) {
    let keys: Vec<f64> = v.iter().map(key).collect();
    permute(v, order_by(&keys));
}

/// Put element `order[k]` at `k`, in place, cycle by cycle (`order` a permutation, each
/// entry marked done as its place is filled): per element type only a loop of swaps,
/// where collecting into a new vector was two more generic functions each in the wasm.
fn permute<T>(v: &mut [T], mut order: Vec<u32>) {
    const DONE: u32 = u32::MAX;
    for start in 0..v.len() {
        // Place k receives the element at `order[k]`; the cycle closes back at `start`,
        // whose element has by then moved on to the cycle's last place.
        let mut k = start;
        while order[k] != DONE {
            let from = order[k] as usize;
            order[k] = DONE;
            if from != start {
                v.swap(k, from);
                k = from;
            }
        }
    }
}

/// Every pair of boxes that overlap, each once as `(i, j)` with `j` seen earlier in a
/// sweep by `min_x` (only boxes still open at `i`'s left side are tested): how the
/// polygon and union stages find the edge pairs that may meet. `pair` returns false to
/// stop the sweep.
pub fn overlapping_pairs(boxes: &[Bbox], pair: &mut dyn FnMut(usize, usize) -> bool) {
    // (A `dyn` callback: one copy of the sweep in the wasm for its four callers.)
    let mut order: Vec<usize> = (0..boxes.len()).collect();
    sort_by_f64_key(&mut order, |&i| boxes[i].min_x);
    let mut active: Vec<usize> = Vec::new();
    for &i in &order {
        active.retain(|&j| boxes[j].max_x >= boxes[i].min_x);
        for &j in &active {
            if boxes[i].overlaps(&boxes[j]) && !pair(i, j) {
                return;
            }
        }
        active.push(i);
    }
}

/// The stable order of `keys` (indices), in f64's total order: (key, index) pairs through
/// the one pair sort, the index breaking ties, so an unstable sort gives the stable order
/// (each `sort_by` or `sort_unstable_by` closure would be a whole copy of a sort).
#[inline(never)]
pub fn order_by(keys: &[f64]) -> Vec<u32> {
    let mut pairs: Vec<(u64, u64)> = (keys.iter().zip(0..))
        .map(|(&k, i)| (total_order_key(k), i))
        .collect();
    pairs.sort_unstable();
    pairs.into_iter().map(|(_, i)| i as u32).collect()
}

/// Sort `[u32; 2]` pairs (first, then second) through the one pair sort: widened to
/// (u64, u64), the same order, sorted and written back (their own sort was a third
/// copy of the sort in the wasm, for the graphs' edges and the outline's pixels).
pub fn sort_u32_pairs(v: &mut [[u32; 2]]) {
    let mut wide: Vec<(u64, u64)> = (v.iter())
        .map(|&[a, b]| (u64::from(a), u64::from(b)))
        .collect();
    wide.sort_unstable();
    for (e, (a, b)) in v.iter_mut().zip(wide) {
        *e = [a as u32, b as u32];
    }
}

/// `x`'s place in f64's total order ([`f64::total_cmp`]) as an unsigned key, for the
/// (u64, u64) sort: a negative number's bits flipped whole (the larger magnitude first),
/// a positive one's sign bit set (above every negative), so −0 < +0 as there.
pub fn total_order_key(x: f64) -> u64 {
    let b = x.to_bits();
    if b >> 63 == 1 {
        !b
    } else {
        b | 1 << 63
    }
}

/// The f64 whose [`total_order_key`] is `k` (its inverse: a list sorted by keys reads its
/// numbers back).
pub fn from_total_order_key(k: u64) -> f64 {
    f64::from_bits(if k >> 63 == 1 { k & !(1 << 63) } else { !k })
}
