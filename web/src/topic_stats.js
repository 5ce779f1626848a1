// What the page itself sees of each topic: samples received, their rate over the last simulated
// second and whether the topic went quiet. The graph channel's own figures (counted in the
// server, before anything is dropped for a slow client) replace these when it is advertised.

const WINDOW_NS = 1e9;
const KEEP = 4096; // stamps kept per topic (a 1 kHz topic over 4 s)

class TopicStat {
  constructor() {
    this.count = 0;
    this.last_ns = -1;
    this.stamps = [];
  }
  add(stamp) {
    this.count++;
    this.last_ns = stamp;
    this.stamps.push(stamp);
    if (this.stamps.length > KEEP) this.stamps.splice(0, this.stamps.length - KEEP / 2);
  }
  /** Samples per simulated second over (now - 1 s, now]. */
  rate(now) {
    let n = 0;
    for (let i = this.stamps.length - 1; i >= 0 && this.stamps[i] > now - WINDOW_NS; i--) n++;
    return n;
  }
  /** The mean interval of the latest samples [ns], or 0 with fewer than two. */
  period() {
    const s = this.stamps;
    const k = Math.min(s.length - 1, 20);
    return k > 0 ? (s[s.length - 1] - s[s.length - 1 - k]) / k : 0;
  }
  rewind(t) {
    while (this.stamps.length && this.stamps[this.stamps.length - 1] > t) this.stamps.pop();
    this.last_ns = this.stamps.length ? this.stamps[this.stamps.length - 1] : -1;
  }
}

export class TopicStats {
  constructor() {
    this.byTopic = new Map();
  }
  clear() {
    this.byTopic.clear();
  }
  add(topic, stamp) {
    let s = this.byTopic.get(topic);
    if (!s) this.byTopic.set(topic, (s = new TopicStat()));
    s.add(stamp);
  }
  rewind(t) {
    for (const s of this.byTopic.values()) s.rewind(t);
  }
  /**
   * The graph channel's topic record, from what was seen: stale when a topic that published
   * before has been quiet for three of its own recent periods.
   */
  info(topic, now) {
    const s = this.byTopic.get(topic);
    if (!s) return { topic, count: 0, rate_hz: 0, last_ns: -1, stale: false, dropped: 0 };
    const p = s.period();
    const stale = p > 0 && now - s.last_ns > Math.max(3 * p, 5e7);
    return { topic, count: s.count, rate_hz: s.rate(now), last_ns: s.last_ns, stale, dropped: 0 };
  }
}
