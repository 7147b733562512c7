//! The seeded mutator: a valid file in, a damaged one out. Each case applies one to four of
//! truncation, bit and byte flips, splices (from the same file or another seed), huge counts
//! (a number replaced by an extreme one, or a 4- or 8-byte window overwritten), NaN and
//! infinities (as text and as IEEE bits), deep nesting (thousands of opening brackets or tags),
//! repeated and deleted chunks, and random insertions. Everything follows from the seed.

use rand::Rng;

/// Numbers a header or a count may be replaced by.
const HUGE: [&str; 12] = [
    "0", "-1", "1", "255", "65536", "2147483648", "4294967295", "4294967296", "100000000000", "18446744073709551615",
    "99999999999999999999999", "1e308",
];
/// Non-finite spellings.
const NON_FINITE: [&str; 8] = ["nan", "NaN", "inf", "-inf", "Infinity", "1e999", "-1e999", "-0"];
/// Openers of nested structures (JSON, TOML, XML, Python tuples, OBJ groups).
const OPENERS: [&str; 7] = ["[", "{", "(", "<a>", "{\"a\":", "a=[", "[[a]]\n"];

/// Applies one to four mutations to `seed`; `others` are splice sources (other valid files).
pub fn mutate(seed: &[u8], others: &[Vec<u8>], rng: &mut impl Rng) -> Vec<u8> {
    let mut b = seed.to_vec();
    let n = rng.random_range(1..=4);
    for _ in 0..n {
        apply(&mut b, others, rng);
    }
    b
}

fn apply(b: &mut Vec<u8>, others: &[Vec<u8>], rng: &mut impl Rng) {
    let len = b.len();
    let at = |rng: &mut dyn rand::RngCore| random_below(rng, len + 1);
    match rng.random_range(0..10) {
        0 => b.truncate(at(rng)),
        1 => {
            for _ in 0..rng.random_range(1..=8) {
                if !b.is_empty() {
                    let i = random_below(rng, b.len());
                    b[i] ^= 1 << rng.random_range(0..8);
                }
            }
        }
        2 => {
            for _ in 0..rng.random_range(1..=4) {
                if !b.is_empty() {
                    let i = random_below(rng, b.len());
                    b[i] = [0u8, 0xff, 0x7f, 0x80, b'\n', b' ', b'-', b'9'][rng.random_range(0..8)];
                }
            }
        }
        3 => {
            // Splice: a chunk of this file or another seed, inserted or overwriting.
            let src: &[u8] = if !others.is_empty() && rng.random_bool(0.5) { &others[random_below(rng, others.len())] } else { b };
            if src.is_empty() {
                return;
            }
            let s = random_below(rng, src.len());
            let e = (s + rng.random_range(1..=256)).min(src.len());
            let chunk = src[s..e].to_vec();
            let i = at(rng);
            if rng.random_bool(0.5) {
                b.splice(i..i, chunk);
            } else {
                let end = (i + chunk.len()).min(b.len());
                b.splice(i..end, chunk);
            }
        }
        4 => huge_count(b, rng),
        5 => non_finite(b, rng),
        6 => {
            let opener = OPENERS[rng.random_range(0..OPENERS.len())];
            let depth = [64, 1_000, 20_000, 200_000][rng.random_range(0..4)];
            let i = at(rng);
            b.splice(i..i, opener.repeat(depth).into_bytes());
        }
        7 => {
            // Repeat a chunk (a line, a record) many times.
            if b.is_empty() {
                return;
            }
            let s = random_below(rng, b.len());
            let e = (s + rng.random_range(1..=64)).min(b.len());
            let chunk = b[s..e].repeat(rng.random_range(2..=2_000));
            b.splice(s..s, chunk);
        }
        8 => {
            if b.is_empty() {
                return;
            }
            let s = random_below(rng, b.len());
            let e = (s + rng.random_range(1..=512)).min(b.len());
            b.drain(s..e);
        }
        _ => {
            let i = at(rng);
            let junk: Vec<u8> = (0..rng.random_range(1..=32)).map(|_| rng.random()).collect();
            b.splice(i..i, junk);
        }
    }
}

fn random_below<R: Rng + ?Sized>(rng: &mut R, n: usize) -> usize {
    if n == 0 { 0 } else { rng.random_range(0..n) }
}

/// Replaces a run of ASCII digits by an extreme number, or overwrites a 4- or 8-byte window
/// with an extreme integer (binary counts and lengths).
fn huge_count(b: &mut Vec<u8>, rng: &mut impl Rng) {
    if rng.random_bool(0.6)
        && let Some((s, e)) = pick_run(b, rng, |c| c.is_ascii_digit())
    {
        b.splice(s..e, HUGE[rng.random_range(0..HUGE.len())].bytes());
        return;
    }
    let width = if rng.random_bool(0.5) { 4 } else { 8 };
    if b.len() < width {
        return;
    }
    let i = random_below(rng, b.len() - width + 1);
    let v: u64 = [u64::MAX, u32::MAX as u64, i32::MAX as u64, 0x8000_0000, 1 << 40, 0][rng.random_range(0..6)];
    b[i..i + width].copy_from_slice(&v.to_le_bytes()[..width]);
}

/// Replaces a number by a non-finite spelling, or overwrites a 4- or 8-byte window with the
/// bits of a NaN or an infinity.
fn non_finite(b: &mut Vec<u8>, rng: &mut impl Rng) {
    if rng.random_bool(0.5)
        && let Some((s, e)) = pick_run(b, rng, |c| c.is_ascii_digit() || c == b'.' || c == b'-' || c == b'e')
    {
        b.splice(s..e, NON_FINITE[rng.random_range(0..NON_FINITE.len())].bytes());
        return;
    }
    if rng.random_bool(0.5) && b.len() >= 4 {
        let i = random_below(rng, b.len() / 4) * 4;
        let v = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, f32::MAX][rng.random_range(0..4)];
        b[i..i + 4].copy_from_slice(&v.to_le_bytes());
    } else if b.len() >= 8 {
        let i = random_below(rng, b.len() / 8) * 8;
        let v = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MAX][rng.random_range(0..4)];
        b[i..i + 8].copy_from_slice(&v.to_le_bytes());
    }
}

/// A random maximal run of bytes satisfying `is`.
fn pick_run(b: &[u8], rng: &mut impl Rng, is: impl Fn(u8) -> bool) -> Option<(usize, usize)> {
    let starts: Vec<usize> = (0..b.len()).filter(|&i| is(b[i]) && (i == 0 || !is(b[i - 1]))).collect();
    if starts.is_empty() {
        return None;
    }
    let s = starts[random_below(rng, starts.len())];
    let e = (s..b.len()).find(|&i| !is(b[i])).unwrap_or(b.len());
    Some((s, e))
}

/// Recomputes the checksum of every PNG chunk, so that a mutated header or pixel stream reaches
/// the decoder instead of failing its CRC check. Stops at the first chunk that does not fit.
pub fn fix_png_crcs(b: &mut [u8]) {
    let mut i = 8;
    while i + 12 <= b.len() {
        let len = u32::from_be_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]) as usize;
        let Some(end) = i.checked_add(8 + len).filter(|e| e + 4 <= b.len()) else { return };
        let crc = crc32fast::hash(&b[i + 4..end]);
        b[end..end + 4].copy_from_slice(&crc.to_be_bytes());
        i = end + 4;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn mutations_follow_from_the_seed_and_change_the_input() {
        let seed = b"ply\nformat ascii 1.0\nelement vertex 3\nend_header\n0 0 0\n1 1 1\n2 2 2\n".to_vec();
        let run = |s: u64| {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(s);
            (0..200).map(|_| mutate(&seed, &[], &mut rng)).collect::<Vec<_>>()
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3), run(4));
        assert!(run(3).iter().filter(|m| **m != seed).count() > 150);
    }
}
