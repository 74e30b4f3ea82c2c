//! The short, stable-toolchain fuzz run of the test suite: each target's body
//! (fuzz/bodies/) on every file of its corpus, then on mutations of them (bytes flipped,
//! inserted, removed, runs repeated, numbers replaced by huge ones or NaN, files cut and
//! spliced), from a fixed seed so a failure replays. No coverage guidance: that is
//! `cargo fuzz`'s job (the README's "Fuzzing"); this keeps every body exercised in CI.

use std::path::Path;

/// Runs `body` on the corpus in `dir` and `iterations` mutants; returns the inputs run.
pub fn run(dir: &str, seed: u64, iterations: usize, body: fn(&[u8])) -> usize {
    let mut files: Vec<Vec<u8>> = std::fs::read_dir(Path::new(dir))
        .unwrap_or_else(|e| panic!("{dir}: {e}"))
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_file())
        .map(|e| std::fs::read(e.path()).unwrap())
        .collect();
    files.sort();
    assert!(!files.is_empty(), "{dir}: empty corpus");
    let mut runs = 0;
    for f in &files {
        body(f);
        runs += 1;
    }
    let mut s = seed | 1;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    for _ in 0..iterations {
        let mut d = files[next() as usize % files.len()].clone();
        for _ in 0..1 + next() % 4 {
            mutate(&mut d, &files, &mut next);
        }
        body(&d);
        runs += 1;
    }
    runs
}

fn mutate(d: &mut Vec<u8>, files: &[Vec<u8>], next: &mut impl FnMut() -> u64) {
    let at = |d: &Vec<u8>, r: u64| {
        if d.is_empty() {
            0
        } else {
            r as usize % d.len()
        }
    };
    match next() % 8 {
        0 if !d.is_empty() => {
            let i = at(d, next());
            d[i] ^= 1 << (next() % 8);
        }
        1 => {
            let i = at(d, next());
            d.insert(i.min(d.len()), next() as u8);
        }
        2 if !d.is_empty() => {
            let i = at(d, next());
            let n = (next() as usize % 16).min(d.len() - i);
            d.drain(i..i + n);
        }
        3 if !d.is_empty() => {
            let i = at(d, next());
            let n = (next() as usize % 32).min(d.len() - i);
            let run: Vec<u8> = d[i..i + n].to_vec();
            for _ in 0..next() % 8 {
                d.splice(i..i, run.iter().copied());
            }
        }
        4 => {
            // A number in text replaced by one no real input has.
            const HUGE: [&str; 6] = ["1e308", "-1e308", "nan", "5e-324", "1e20", "-0"];
            let text = String::from_utf8_lossy(d);
            let digits: Vec<usize> = text
                .char_indices()
                .filter(|(_, c)| c.is_ascii_digit())
                .map(|(i, _)| i)
                .collect();
            if let Some(&i) = digits.get(next() as usize % digits.len().max(1)) {
                if i < d.len() {
                    let h = HUGE[next() as usize % HUGE.len()].as_bytes();
                    d.splice(i..i + 1, h.iter().copied());
                }
            }
        }
        5 => {
            let cut = at(d, next());
            d.truncate(cut);
        }
        6 => {
            let other = &files[next() as usize % files.len()];
            if !other.is_empty() {
                let i = at(d, next()).min(d.len());
                let j = next() as usize % other.len();
                d.truncate(i);
                d.extend_from_slice(&other[j..]);
            }
        }
        _ => {
            let i = at(d, next());
            for b in d.iter_mut().skip(i).take(8) {
                *b = [0u8, 0xFF, 0x7F, 0x80][next() as usize % 4];
            }
        }
    }
}
