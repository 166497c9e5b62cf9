//! Request limits of one provider endpoint and key: how many requests may be under way at once,
//! and how many requests and tokens per minute. Limits belong to the account, not to a role, so
//! every model that talks to the same endpoint with the same key (an agent and a learner, or the
//! cells of a bench) shares one [`Gate`], found in a process-wide registry.

use std::collections::{HashMap, VecDeque};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Duration;

use sha2::{Digest, Sha256};
use tokio::sync::{Semaphore, SemaphorePermit};
use tokio::time::Instant;

use super::config::{Limits, RequestOrder};
use super::turns::{self, Turns};

/// Requests and tokens per minute over a sliding window, and a concurrency cap.
pub struct Gate {
    slots: Semaphore,
    /// Set when the endpoint takes one request at a time (`max_concurrent = 1`) or is seen
    /// cutting one stream off for another: from then on its requests take turns.
    serial: std::sync::atomic::AtomicBool,
    /// Whose turn it is once serial, in the run's [`RequestOrder`].
    lanes: Turns,
    order: RequestOrder,
    /// Attempts side by side share it; once serial, each takes it alone, and so also waits for
    /// the attempts that were under way when the endpoint turned serial.
    drain: tokio::sync::RwLock<()>,
    /// The messages of the last request answered, for what a server with one prompt cache
    /// can reuse of the next.
    last_prompt: Mutex<Vec<crate::llm::Message>>,
    /// Whether the endpoint ends whole replies with a finish reason, as its replies showed.
    finish_reasons: super::openai::FinishReasons,
    rpm: Option<u32>,
    tpm: Option<u64>,
    window: Mutex<VecDeque<(Instant, u64)>>,
}

impl Gate {
    pub fn new(limits: Limits) -> Gate {
        Gate {
            slots: Semaphore::new(limits.max_concurrent.max(1)),
            serial: std::sync::atomic::AtomicBool::new(limits.max_concurrent <= 1),
            lanes: Turns::holding(limits.turn_hold),
            order: limits.order,
            drain: tokio::sync::RwLock::new(()),
            last_prompt: Mutex::new(Vec::new()),
            finish_reasons: Default::default(),
            rpm: limits.requests_per_minute,
            tpm: limits.tokens_per_minute,
            window: Mutex::new(VecDeque::new()),
        }
    }

    /// From now on, one request at a time.
    pub fn make_serial(&self) {
        self.serial.store(true, std::sync::atomic::Ordering::SeqCst);
    }

    pub fn is_serial(&self) -> bool {
        self.serial.load(std::sync::atomic::Ordering::SeqCst)
    }

    /// Held for the whole of one attempt at a request: side by side with others until the
    /// endpoint turns serial; then alone, in the run's [`RequestOrder`], after every attempt
    /// under way has ended. Taken before [`Gate::enter`], so that a request waiting for its
    /// turn holds no slot.
    pub async fn turn(&self) -> Turn<'_> {
        if !self.is_serial() {
            return Turn::Shared(self.drain.read().await);
        }
        let lane = match self.order {
            RequestOrder::CacheAware => self.lanes.take().await,
            RequestOrder::Arrival => self.lanes.take_in_arrival_order().await,
        };
        Turn::Alone(lane, self.drain.write().await)
    }

    /// What the endpoint's replies showed of its finish reasons (see
    /// [`super::openai::FinishReasons`]); shared by every model on the endpoint.
    pub fn finish_reasons(&self) -> &super::openai::FinishReasons {
        &self.finish_reasons
    }

    pub fn order(&self) -> RequestOrder {
        self.order
    }

    /// Keeps `messages` as the last request answered and gives back the one before.
    pub fn swap_last_prompt(&self, messages: &[crate::llm::Message]) -> Vec<crate::llm::Message> {
        std::mem::replace(&mut *self.last_prompt.lock().unwrap_or_else(|p| p.into_inner()), messages.to_vec())
    }

    /// Waits for a free slot and for room in the last minute's budget for a request of about
    /// `tokens` tokens, then books it. The slot is held until the permit is dropped.
    pub async fn enter(&self, tokens: u64) -> Option<SemaphorePermit<'_>> {
        let permit = self.slots.acquire().await.ok()?;
        self.book(tokens).await;
        Some(permit)
    }

    async fn book(&self, tokens: u64) {
        if self.rpm.is_none() && self.tpm.is_none() {
            return;
        }
        loop {
            let wait = {
                // A poisoned lock only means another request panicked while booking; the
                // window itself is still a valid list of bookings.
                let mut w = self.window.lock().unwrap_or_else(|p| p.into_inner());
                let now = Instant::now();
                while w.front().is_some_and(|(t, _)| now.duration_since(*t) >= Duration::from_secs(60)) {
                    w.pop_front();
                }
                let used: u64 = w.iter().map(|(_, n)| n).sum();
                let too_many = self.rpm.is_some_and(|r| w.len() as u32 >= r);
                let too_big = self.tpm.is_some_and(|t| !w.is_empty() && used + tokens > t);
                if !too_many && !too_big {
                    w.push_back((now, tokens));
                    None
                } else {
                    w.front().map(|(t, _)| Duration::from_secs(60).saturating_sub(now.duration_since(*t)) + Duration::from_millis(5))
                }
            };
            match wait {
                None => return,
                Some(d) => tokio::time::sleep(d).await,
            }
        }
    }

    /// Requests booked in the last minute.
    pub fn booked(&self) -> usize {
        self.window.lock().unwrap_or_else(|p| p.into_inner()).len()
    }
}

/// One attempt's turn at an endpoint (see [`Gate::turn`]).
pub enum Turn<'a> {
    Shared(tokio::sync::RwLockReadGuard<'a, ()>),
    Alone(turns::Turn<'a>, tokio::sync::RwLockWriteGuard<'a, ()>),
}

impl Turn<'_> {
    pub fn is_alone(&self) -> bool {
        matches!(self, Turn::Alone(..))
    }
}

/// Who is being limited: the endpoint and a digest of the key (the key itself is not kept).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
struct Account {
    base_url: String,
    key_digest: [u8; 32],
    limits: (usize, Option<u32>, Option<u64>, RequestOrder, Duration),
}

/// The gate shared by every model of this process that uses `base_url` with `key` under
/// `limits`.
pub fn shared_gate(base_url: &str, key: Option<&str>, limits: Limits) -> Arc<Gate> {
    static GATES: OnceLock<Mutex<HashMap<Account, Arc<Gate>>>> = OnceLock::new();
    let account = Account {
        base_url: base_url.trim_end_matches('/').to_string(),
        key_digest: Sha256::digest(key.unwrap_or("").as_bytes()).into(),
        limits: (limits.max_concurrent, limits.requests_per_minute, limits.tokens_per_minute, limits.order, limits.turn_hold),
    };
    let mut gates = GATES.get_or_init(Default::default).lock().unwrap_or_else(|p| p.into_inner());
    gates.entry(account).or_insert_with(|| Arc::new(Gate::new(limits))).clone()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn per_minute(rpm: u32) -> Limits {
        Limits { requests_per_minute: Some(rpm), ..Limits::default() }
    }

    #[tokio::test(start_paused = true)]
    async fn requests_per_minute_are_limited() {
        let gate = Gate::new(per_minute(2));
        let start = Instant::now();
        drop(gate.enter(1).await);
        drop(gate.enter(1).await);
        assert!(start.elapsed() < Duration::from_secs(1));
        // With paused time the sleep ends at once; the clock still shows the wait.
        drop(gate.enter(1).await);
        assert!(start.elapsed() >= Duration::from_secs(60));
        assert_eq!(gate.booked(), 1);
    }

    #[test]
    fn one_gate_per_endpoint_and_key() {
        let a = shared_gate("http://limits-test:1/v1", Some("k1"), per_minute(5));
        let b = shared_gate("http://limits-test:1/v1/", Some("k1"), per_minute(5));
        let other_key = shared_gate("http://limits-test:1/v1", Some("k2"), per_minute(5));
        let other_host = shared_gate("http://limits-test:2/v1", Some("k1"), per_minute(5));
        assert!(Arc::ptr_eq(&a, &b));
        assert!(!Arc::ptr_eq(&a, &other_key) && !Arc::ptr_eq(&a, &other_host));
    }
}

#[cfg(test)]
mod serial_tests {
    use super::*;

    #[tokio::test]
    async fn a_serial_gate_lets_one_request_through_at_a_time() {
        let gate = Gate::new(Limits::default());
        let before = gate.turn().await;
        assert!(!before.is_alone() && !gate.turn().await.is_alone(), "requests run side by side until told otherwise");
        gate.make_serial();
        // A request under way from before the switch still holds its shared turn: the first
        // serial one waits for it.
        let first = gate.turn();
        tokio::pin!(first);
        assert!(futures_util::poll!(first.as_mut()).is_pending(), "the first serial request waits for the one under way");
        drop(before);
        let first = first.await;
        assert!(first.is_alone());
        let second = gate.turn();
        tokio::pin!(second);
        assert!(futures_util::poll!(second.as_mut()).is_pending(), "a second request waits while the first holds the gate");
        drop(first);
        assert!(second.await.is_alone());
    }

    #[test]
    fn one_slot_endpoints_take_turns_from_the_start() {
        assert!(Gate::new(Limits { max_concurrent: 1, ..Limits::default() }).is_serial());
        assert!(!Gate::new(Limits { max_concurrent: 2, ..Limits::default() }).is_serial());
    }
}
