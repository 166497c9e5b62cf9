//! Shares of a bench: the fixed order of its runs and which of them a shard runs.

use serde::{Deserialize, Serialize};

/// One share of a bench: runs whose position in the fixed order is `index` modulo `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: u64,
    pub count: u64,
}

pub(super) fn parse_shard(text: &str) -> std::result::Result<Shard, String> {
    let (i, n) = text.split_once('/').ok_or_else(|| format!("'{text}' is not I/N (for example 0/4)"))?;
    let index: u64 = i.trim().parse().map_err(|_| format!("'{i}' in --shard {text} is not a number"))?;
    let count: u64 = n.trim().parse().map_err(|_| format!("'{n}' in --shard {text} is not a number"))?;
    if count == 0 || index >= count {
        return Err(format!("--shard {text}: I must be at least 0 and less than N (0-based, as a Kubernetes Indexed Job numbers its pods)"));
    }
    Ok(Shard { index, count })
}

/// A bench's runs in their fixed order, environment × method (row) × seed, as (environment,
/// row, seed); a row with `Some(env)` is tested on that environment only (a run's library).
/// A shard takes the runs whose index here is its own modulo the count.
pub(super) fn plan(envs: &[String], rows: &[Option<&str>], seeds: u64) -> Vec<(usize, usize, u64)> {
    let mut order = Vec::new();
    for (e, env) in envs.iter().enumerate() {
        for (r, only) in rows.iter().enumerate() {
            if only.is_some_and(|o| o != env) {
                continue;
            }
            for seed in 0..seeds {
                order.push((e, r, seed));
            }
        }
    }
    order
}

pub(super) fn in_shard(position: usize, shard: Option<Shard>) -> bool {
    shard.is_none_or(|s| position as u64 % s.count == s.index)
}

/// Below a shard's own table: it is not the bench's.
pub(super) fn shard_note(shard: Shard, runs: usize, total: usize) -> String {
    format!(
        "Shard {}/{} of the bench: {runs} of its {total} runs. A cell another shard runs shows –, and an average is over this shard's cells only; `learnact bench --merge OUT DIR...` of every shard's folder gives the bench's table.\n",
        shard.index, shard.count
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_order_is_environment_then_method_then_seed() {
        let envs = vec!["blockworld".to_string(), "gripper".to_string()];
        let order = plan(&envs, &[None, None], 2);
        assert_eq!(order, vec![(0, 0, 0), (0, 0, 1), (0, 1, 0), (0, 1, 1), (1, 0, 0), (1, 0, 1), (1, 1, 0), (1, 1, 1)]);
        // A run's library row stands only under its own environment.
        assert_eq!(plan(&envs, &[None, Some("gripper")], 1), vec![(0, 0, 0), (1, 0, 0), (1, 1, 0)]);
        let shard = Some(Shard { index: 1, count: 3 });
        let mine: Vec<usize> = (0..order.len()).filter(|p| in_shard(*p, shard)).collect();
        assert_eq!(mine, vec![1, 4, 7]);
    }
}
