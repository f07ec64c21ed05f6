//! Byte mutations of valid files for the readers' no-panic property tests: flips, truncation,
//! insertion, and a header number replaced by a huge one.

use proptest::prelude::*;

/// One mutation.
#[derive(Debug, Clone)]
pub enum Mutation {
    Flip(usize, u8),
    Truncate(usize),
    Insert(usize, Vec<u8>),
    BigNumber(usize),
}

pub fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Mutation::Flip(i, b)),
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), proptest::collection::vec(any::<u8>(), 1..8))
            .prop_map(|(i, v)| Mutation::Insert(i, v)),
        any::<usize>().prop_map(Mutation::BigNumber),
    ]
}

pub fn apply(bytes: &mut Vec<u8>, m: &Mutation) {
    if bytes.is_empty() {
        return;
    }
    match m {
        Mutation::Flip(i, b) => {
            let i = i % bytes.len();
            bytes[i] = *b;
        }
        Mutation::Truncate(i) => bytes.truncate(i % bytes.len()),
        Mutation::Insert(i, v) => {
            let i = i % bytes.len();
            bytes.splice(i..i, v.iter().copied());
        }
        // a header count or size replaced by a huge one
        Mutation::BigNumber(i) => {
            let digits: Vec<usize> = (0..bytes.len().min(200))
                .filter(|&j| bytes[j].is_ascii_digit())
                .collect();
            if !digits.is_empty() {
                let j = digits[i % digits.len()];
                bytes.splice(j..j, b"99999999999".iter().copied());
            }
        }
    }
}
