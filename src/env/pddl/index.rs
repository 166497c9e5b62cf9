//! Ground actions by (schema, objects): how a call with object arguments finds its action id.

use rustc_hash::FxHashMap;

use super::state::{ActionId, ObjId};

/// Ground actions by (schema, objects). Arguments are packed into one integer when they fit,
/// which keeps a lookup free of allocation on the step path.
#[derive(Debug, Clone, Default)]
pub(super) struct ActionIndex {
    packed: FxHashMap<(usize, u64), ActionId>,
    wide: FxHashMap<(usize, Vec<ObjId>), ActionId>,
}

impl ActionIndex {
    /// Seven bits per object for up to nine arguments, else the wide map.
    fn pack(args: &[ObjId]) -> Option<u64> {
        if args.len() > 9 || args.iter().any(|&a| a >= 127) {
            return None;
        }
        Some(args.iter().fold(args.len() as u64, |k, &a| (k << 7) | (a as u64 + 1)))
    }

    pub(super) fn get(&self, schema: usize, args: &[ObjId]) -> Option<ActionId> {
        match Self::pack(args) {
            Some(k) => self.packed.get(&(schema, k)).copied(),
            None => self.wide.get(&(schema, args.to_vec())).copied(),
        }
    }

    pub(super) fn insert(&mut self, schema: usize, args: &[ObjId], id: ActionId) {
        match Self::pack(args) {
            Some(k) => self.packed.insert((schema, k), id),
            None => self.wide.insert((schema, args.to_vec()), id),
        };
    }
}
