//! The entities of one ALFWorld game: what each PDDL object is (its kind), the receptacles and
//! objects with their static properties, and the facts about them that no action changes.
//!
//! They sit in a file of their own, below the rules, the goal test and the text, so that each of
//! those reads the same tables without knowing the `Game` that loads them: the game is built
//! from these parts, not the other way round.

use rustc_hash::{FxHashMap, FxHashSet};

/// What kind of thing a PDDL object is (its declared type in the ALFRED domain).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    Agent,
    Location,
    Receptacle,
    Object,
    RType,
    OType,
    Other,
}

impl Kind {
    pub fn from_pddl_type(ty: &str) -> Kind {
        match ty {
            "agent" => Kind::Agent,
            "location" => Kind::Location,
            "receptacle" => Kind::Receptacle,
            "object" => Kind::Object,
            "rtype" => Kind::RType,
            "otype" => Kind::OType,
            _ => Kind::Other,
        }
    }
}

/// One declared PDDL object. `index` is its position among the entities of its kind, which are
/// kept in id order (the order the engine lists them in).
#[derive(Debug, Clone)]
pub struct Entity {
    pub id: String,
    pub name: String,
    pub kind: Kind,
    pub index: usize,
}

/// Static properties of an object (`VAL_ACTION_OBJECTS` flags written into the problem).
#[derive(Debug, Clone, Default)]
pub struct ObjInfo {
    pub entity: usize,
    pub types: Vec<usize>,
    pub pickupable: bool,
    pub cleanable: bool,
    pub heatable: bool,
    pub coolable: bool,
    pub toggleable: bool,
    pub sliceable: bool,
    pub moveable: bool,
    pub receptacle_object: bool,
    /// Knife or butter knife: what `slice` needs in hand.
    pub sharp: bool,
}

#[derive(Debug, Clone, Default)]
pub struct RecepInfo {
    pub entity: usize,
    pub types: Vec<usize>,
    pub location: Option<usize>,
    pub openable: bool,
    pub microwave: bool,
    pub fridge: bool,
    pub sinkbasin: bool,
}

/// The static tables of one game. Entity, receptacle, object and location numbers index these
/// vectors, in id order; the dynamic state (`rules::State`) uses the same numbers.
#[derive(Debug, Default)]
pub struct Entities {
    /// Every declared PDDL object, in id order.
    pub all: Vec<Entity>,
    pub receptacles: Vec<RecepInfo>,
    pub objects: Vec<ObjInfo>,
    /// Entity indices of the locations, in id order.
    pub locations: Vec<usize>,
    pub agent: Option<usize>,
    /// Receptacle indices at each location, in id order.
    pub receptacles_at: Vec<Vec<usize>>,
    /// (receptacle type entity, object type entity) pairs of `canContain`.
    pub can_contain: FxHashSet<(usize, usize)>,
    /// `inReceptacleObject inner outer` (object indices); no action changes it.
    pub in_receptacle_object: Vec<(usize, usize)>,
    /// Initial facts of predicates the rules do not model, kept for goals that mention them.
    pub other_facts: FxHashSet<Vec<usize>>,
    pub other_fact_preds: FxHashMap<String, usize>,
    pub by_id: FxHashMap<String, usize>,
}

impl Entities {
    pub fn recep_name(&self, r: usize) -> &str {
        &self.all[self.receptacles[r].entity].name
    }

    pub fn object_name(&self, o: usize) -> &str {
        &self.all[self.objects[o].entity].name
    }

    pub fn location_name(&self, l: usize) -> &str {
        &self.all[self.locations[l]].name
    }

    /// Whether receptacle `r` may hold object `o` (`canContain` over their types).
    pub fn can_contain(&self, r: usize, o: usize) -> bool {
        self.receptacles[r].types.iter().any(|&rt| self.objects[o].types.iter().any(|&ot| self.can_contain.contains(&(rt, ot))))
    }

    pub fn receptacle_count(&self) -> usize {
        self.receptacles.iter().filter(|r| r.location.is_some()).count()
    }

    /// Objects that occur in the scene (declared bare class names such as `Apple - object` are
    /// not counted).
    pub fn object_count(&self) -> usize {
        self.objects.iter().filter(|o| !o.types.is_empty()).count()
    }
}
