//! The bit-set states of a grounded task, and the ids of its objects, atoms and actions.

pub type ObjId = u16;
pub type AtomId = u32;
pub type ActionId = u32;

/// A set of ground atoms, one bit per atom of the task.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct State {
    bits: Vec<u64>,
}

impl State {
    pub fn empty(atoms: usize) -> State {
        State { bits: vec![0; atoms.div_ceil(64)] }
    }

    #[inline]
    pub fn contains(&self, atom: AtomId) -> bool {
        let i = atom as usize;
        self.bits.get(i / 64).is_some_and(|w| w & (1 << (i % 64)) != 0)
    }

    #[inline]
    pub fn insert(&mut self, atom: AtomId) {
        let i = atom as usize;
        if i / 64 >= self.bits.len() {
            self.bits.resize(i / 64 + 1, 0);
        }
        self.bits[i / 64] |= 1 << (i % 64);
    }

    #[inline]
    pub fn remove(&mut self, atom: AtomId) {
        let i = atom as usize;
        if let Some(w) = self.bits.get_mut(i / 64) {
            *w &= !(1 << (i % 64));
        }
    }

    pub fn iter(&self) -> impl Iterator<Item = AtomId> + '_ {
        self.bits.iter().enumerate().flat_map(|(wi, &w)| {
            let mut word = w;
            std::iter::from_fn(move || {
                if word == 0 {
                    return None;
                }
                let tz = word.trailing_zeros();
                word &= word - 1;
                Some((wi * 64) as AtomId + tz)
            })
        })
    }

    pub fn len(&self) -> usize {
        self.bits.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// The atoms that hold in exactly one of the two states, in id order: what a step changed.
    pub fn changed_atoms(&self, other: &State) -> Vec<AtomId> {
        let words = self.bits.len().max(other.bits.len());
        let mut out = Vec::new();
        for wi in 0..words {
            let mut word = self.bits.get(wi).copied().unwrap_or(0) ^ other.bits.get(wi).copied().unwrap_or(0);
            while word != 0 {
                out.push((wi * 64) as AtomId + word.trailing_zeros());
                word &= word - 1;
            }
        }
        out
    }

    pub fn is_empty(&self) -> bool {
        self.bits.iter().all(|&w| w == 0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_bits() {
        let mut s = State::empty(3);
        s.insert(130);
        s.insert(2);
        assert_eq!(s.iter().collect::<Vec<_>>(), vec![2, 130]);
        s.remove(2);
        assert!(!s.contains(2) && s.contains(130));
    }
}
