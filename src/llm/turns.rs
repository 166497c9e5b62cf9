//! Turn-taking on an endpoint that serves one request at a time. Such a server (llama.cpp,
//! llama-cpp-python) keeps one prompt cache and reuses the longest prefix its next request
//! shares with the one before. Episodes run side by side, so in arrival order consecutive
//! requests come from different episodes and each re-reads its whole history. Here a request
//! belongs to a lane (an episode, or one learner sample's chain of calls): once a lane has had a
//! turn, the next turn waits for that lane while it is open and asks again soon, so an
//! episode's steps go back to back and each re-reads only its newest turn. Other requests go in
//! arrival order. Endpoints with many slots never take turns (see [`super::limits::Gate`]).

use std::collections::{BTreeMap, HashMap};
use std::future::Future;
use std::sync::OnceLock;
use std::time::Duration;

use parking_lot::Mutex;
use tokio::sync::Notify;
use tokio::time::Instant;

/// How long the turn waits for the lane that had it, unless `[limits] turn_hold_secs` says
/// otherwise. Between two steps an episode only parses a reply and takes a step (milliseconds,
/// a little more for a learned call in the sandbox); a lane that stays quiet this long gives its
/// turn up, so a stall costs at most this much.
pub const HOLD: Duration = Duration::from_secs(3);

tokio::task_local! {
    static LANE: u64;
}

/// Lanes open in this process, with how many scopes hold each, and a signal when one closes.
fn open_lanes() -> &'static (Mutex<HashMap<u64, usize>>, Notify) {
    static OPEN: OnceLock<(Mutex<HashMap<u64, usize>>, Notify)> = OnceLock::new();
    OPEN.get_or_init(|| (Mutex::new(HashMap::new()), Notify::new()))
}

fn lane_is_open(lane: u64) -> bool {
    open_lanes().0.lock().contains_key(&lane)
}

/// Marks a lane open while it lives.
struct OpenLane(u64);

impl OpenLane {
    fn open(lane: u64) -> OpenLane {
        *open_lanes().0.lock().entry(lane).or_insert(0) += 1;
        OpenLane(lane)
    }
}

impl Drop for OpenLane {
    fn drop(&mut self) {
        let (lanes, closed) = open_lanes();
        let mut lanes = lanes.lock();
        if let Some(n) = lanes.get_mut(&self.0) {
            *n -= 1;
            if *n == 0 {
                lanes.remove(&self.0);
            }
        }
        drop(lanes);
        closed.notify_waiters();
    }
}

/// Runs `work` with every model request it makes in lane `lane`.
pub async fn in_lane<F: Future>(lane: u64, work: F) -> F::Output {
    let _open = OpenLane::open(lane);
    LANE.scope(lane, work).await
}

/// The lane of the running task, if it is in one.
pub fn current_lane() -> Option<u64> {
    LANE.try_with(|l| *l).ok()
}

#[derive(Default)]
struct State {
    busy: bool,
    /// The lane of the last finished turn, and when it finished.
    last: Option<(u64, Instant)>,
    /// Waiting requests by arrival ticket, with their lanes.
    waiting: BTreeMap<u64, Option<u64>>,
    next_ticket: u64,
}

impl State {
    /// The lane the free turn is kept for (for `hold` after its last turn), and until when.
    fn reserved(&self, now: Instant, hold: Duration) -> Option<(u64, Instant)> {
        self.last.filter(|(lane, at)| now < *at + hold && lane_is_open(*lane)).map(|(lane, at)| (lane, at + hold))
    }

    /// Whether the request with `ticket` goes now; otherwise until when at most it should wait
    /// before looking again (`None`: until something changes).
    fn may_go(&self, ticket: u64, now: Instant, hold: Duration) -> Result<(), Option<Instant>> {
        if self.busy {
            return Err(None);
        }
        let first_of = |lane: Option<u64>| self.waiting.iter().find(|(_, l)| **l == lane).map(|(t, _)| *t);
        match self.reserved(now, hold) {
            Some((lane, until)) => match first_of(Some(lane)) {
                Some(t) if t == ticket => Ok(()),
                Some(_) => Err(None),
                None => Err(Some(until)),
            },
            None => match self.waiting.keys().next() {
                Some(t) if *t == ticket => Ok(()),
                _ => Err(None),
            },
        }
    }
}

/// The turns of one endpoint.
pub struct Turns {
    state: Mutex<State>,
    changed: Notify,
    /// How long the turn waits for the lane that had it.
    hold: Duration,
}

impl Default for Turns {
    fn default() -> Turns {
        Turns::holding(HOLD)
    }
}

/// Holds the endpoint's one turn until dropped.
pub struct Turn<'a> {
    turns: &'a Turns,
    lane: Option<u64>,
}

impl Drop for Turn<'_> {
    fn drop(&mut self) {
        let mut state = self.turns.state.lock();
        state.busy = false;
        state.last = self.lane.map(|l| (l, Instant::now()));
        drop(state);
        self.turns.changed.notify_waiters();
    }
}

/// Takes a waiting request off the list if it is given up before its turn.
struct Ticket<'a> {
    turns: &'a Turns,
    ticket: u64,
}

impl Drop for Ticket<'_> {
    fn drop(&mut self) {
        self.turns.state.lock().waiting.remove(&self.ticket);
        self.turns.changed.notify_waiters();
    }
}

impl Turns {
    /// Turns whose lane keeps the turn for `hold` after its last one.
    pub fn holding(hold: Duration) -> Turns {
        Turns { state: Mutex::new(State::default()), changed: Notify::new(), hold }
    }

    /// Waits for the turn of a request in the current task's lane.
    pub async fn take(&self) -> Turn<'_> {
        self.take_as(current_lane()).await
    }

    /// Waits for the turn in plain arrival order, as if no request were in a lane.
    pub async fn take_in_arrival_order(&self) -> Turn<'_> {
        self.take_as(None).await
    }

    async fn take_as(&self, lane: Option<u64>) -> Turn<'_> {
        let ticket = {
            let mut state = self.state.lock();
            let t = state.next_ticket;
            state.next_ticket += 1;
            state.waiting.insert(t, lane);
            Ticket { turns: self, ticket: t }
        };
        loop {
            let changed = self.changed.notified();
            let closed = open_lanes().1.notified();
            tokio::pin!(changed, closed);
            changed.as_mut().enable();
            closed.as_mut().enable();
            let wait = {
                let mut state = self.state.lock();
                match state.may_go(ticket.ticket, Instant::now(), self.hold) {
                    Ok(()) => {
                        state.busy = true;
                        state.waiting.remove(&ticket.ticket);
                        drop(state);
                        std::mem::forget(ticket);
                        return Turn { turns: self, lane };
                    }
                    Err(until) => until,
                }
            };
            match wait {
                Some(until) => {
                    tokio::select! {
                        _ = &mut changed => {}
                        _ = &mut closed => {}
                        _ = tokio::time::sleep_until(until) => {}
                    }
                }
                None => {
                    tokio::select! {
                        _ = &mut changed => {}
                        _ = &mut closed => {}
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;

    /// Two lanes of three requests each, started together: each lane's requests go back to
    /// back instead of alternating.
    #[tokio::test(start_paused = true)]
    async fn a_lane_keeps_the_turn_while_it_asks_again() {
        let turns = Arc::new(Turns::default());
        let order = Arc::new(Mutex::new(Vec::new()));
        let lane = |id: u64| {
            let (turns, order) = (turns.clone(), order.clone());
            in_lane(id, async move {
                for step in 0..3 {
                    let turn = turns.take().await;
                    order.lock().push((id, step));
                    // The reply arrives; the other lane is already waiting by now.
                    tokio::task::yield_now().await;
                    drop(turn);
                    // Parsing the reply and stepping the environment.
                    tokio::task::yield_now().await;
                }
            })
        };
        tokio::join!(lane(1), lane(2));
        let lanes: Vec<u64> = order.lock().iter().map(|(l, _)| *l).collect();
        assert!(lanes == [1, 1, 1, 2, 2, 2] || lanes == [2, 2, 2, 1, 1, 1], "{lanes:?}");
    }

    /// A longer hold keeps the turn for a lane whose steps take longer than the default hold:
    /// lane 1 takes ten seconds between its requests, lane 2 waits all along, and still lane 1's
    /// requests go back to back.
    #[tokio::test(start_paused = true)]
    async fn a_longer_hold_keeps_the_turn_for_a_slow_lane() {
        for (hold, expected) in [(Duration::from_secs(60), [1, 1, 1, 2]), (HOLD, [1, 2, 1, 1])] {
            let turns = Arc::new(Turns::holding(hold));
            let order = Arc::new(Mutex::new(Vec::new()));
            let slow = {
                let (turns, order) = (turns.clone(), order.clone());
                tokio::spawn(in_lane(1, async move {
                    for step in 0..3 {
                        if step > 0 {
                            tokio::time::sleep(Duration::from_secs(10)).await;
                        }
                        let _turn = turns.take().await;
                        order.lock().push(1);
                    }
                }))
            };
            while order.lock().is_empty() {
                tokio::task::yield_now().await;
            }
            let waiting = {
                let (turns, order) = (turns.clone(), order.clone());
                tokio::spawn(in_lane(2, async move {
                    let _turn = turns.take().await;
                    order.lock().push(2);
                }))
            };
            slow.await.unwrap();
            waiting.await.unwrap();
            assert_eq!(*order.lock(), expected, "hold {hold:?}");
        }
    }

    /// Without lanes, requests go in arrival order.
    #[tokio::test]
    async fn requests_outside_lanes_go_in_arrival_order() {
        let turns = Arc::new(Turns::default());
        let first = turns.take().await;
        let order = Arc::new(Mutex::new(Vec::new()));
        let mut waiting = Vec::new();
        for i in 0..3 {
            let (queue, order) = (turns.clone(), order.clone());
            waiting.push(tokio::spawn(async move {
                let _turn = queue.take().await;
                order.lock().push(i);
            }));
            // Each request arrives before the next one.
            while turns.state.lock().waiting.len() < i + 1 {
                tokio::task::yield_now().await;
            }
        }
        drop(first);
        for w in waiting {
            w.await.unwrap();
        }
        assert_eq!(*order.lock(), vec![0, 1, 2]);
    }

    /// A lane that has closed does not hold the turn: the next lane goes at once, without
    /// waiting out the hold.
    #[tokio::test(start_paused = true)]
    async fn a_closed_lane_gives_its_turn_up_at_once() {
        let turns = Arc::new(Turns::default());
        in_lane(7, async {
            drop(turns.take().await);
        })
        .await;
        let start = Instant::now();
        in_lane(8, async {
            drop(turns.take().await);
        })
        .await;
        assert!(start.elapsed() < HOLD, "waited {:?} for a lane that had ended", start.elapsed());
    }

    /// A lane that stays quiet gives the turn up after the hold; a waiting request given up
    /// leaves the queue.
    #[tokio::test(start_paused = true)]
    async fn a_quiet_lane_gives_the_turn_up_after_the_hold() {
        let turns = Arc::new(Turns::default());
        let (release, quiet) = tokio::sync::oneshot::channel::<()>();
        let holder = {
            let turns = turns.clone();
            tokio::spawn(in_lane(1, async move {
                drop(turns.take().await);
                // Open, but not asking again.
                let _ = quiet.await;
            }))
        };
        while turns.state.lock().last.is_none() {
            tokio::task::yield_now().await;
        }
        let start = Instant::now();
        let abandoned = {
            let turns = turns.clone();
            tokio::spawn(in_lane(3, async move {
                let _turn = turns.take().await;
            }))
        };
        tokio::task::yield_now().await;
        abandoned.abort();
        let _ = abandoned.await;
        in_lane(2, async {
            drop(turns.take().await);
        })
        .await;
        assert!(start.elapsed() >= HOLD, "took the turn after {:?}", start.elapsed());
        assert!(turns.state.lock().waiting.is_empty());
        let _ = release.send(());
        holder.await.unwrap();
    }
}
