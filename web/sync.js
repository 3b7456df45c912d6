// Looping videos of one task on one shared clock. Every clip follows the clock, not another
// clip: small drifts (a drag, a stall, a loop point) are absorbed by a slightly faster or slower
// playback rate, and only a large one (a tab switch, a long stall) is seeked, at most once per
// clip every `seekGapMs`, so there are never seek storms. Measures what the researcher needs to
// exclude trials whose playback was bad.
"use strict";

class SyncedLoops {
  constructor(videos, fps) {
    this.videos = videos;
    this.frame = 1 / (fps || 25);
    this.seekGapMs = 2000;
    this.bigDrift = 0.15;  // s: above this, seek instead of bending the rate
    this.stats = { clips: 0, samples: 0, spreads: [], seeks: 0, stalls: 0, presented: new Map(), dropped: 0, total: 0 };
    this.lastSeek = new Map();
    this.onVisible = () => { if (!document.hidden) this.tick(); };
    this.adopt(videos);
  }

  adopt(videos) {
    this.videos = videos;
    this.stats.clips += videos.length;
    for (const v of videos) {
      v.addEventListener("waiting", () => {
        // A loop point makes the element wait for a moment: not a stall of the network or decoder.
        const d = v.duration || 0, edge = 2 * this.frame;
        if (v.currentTime > edge && v.currentTime < d - edge) this.stats.stalls++;
      });
      this.countFrames(v);
    }
  }

  // From now on the clock drives other videos (the next pair of a forced choice; call start()
  // after), and its report covers every clip it has driven in the trial.
  follow(videos) {
    this.stop();
    for (const v of this.videos) {
      const q = this.quality(v);
      this.stats.dropped += q.droppedVideoFrames || 0;
      this.stats.total += q.totalVideoFrames || 0;
    }
    this.adopt(videos);
  }

  quality(v) { return (v.getVideoPlaybackQuality && v.getVideoPlaybackQuality()) || {}; }

  countFrames(v) {
    if (!v.requestVideoFrameCallback) return;
    const step = (_, meta) => {
      this.stats.presented.set(v, meta.presentedFrames);
      if (this.timer) v.requestVideoFrameCallback(step);
    };
    v.requestVideoFrameCallback(step);
  }

  start() {
    this.t0 = performance.now();
    for (const v of this.videos) { v.currentTime = 0; v.play().catch(() => {}); }
    this.timer = setInterval(() => this.tick(), 100);
    document.addEventListener("visibilitychange", this.onVisible);  // once: the same function
  }

  stop() {
    clearInterval(this.timer);
    this.timer = null;
    document.removeEventListener("visibilitychange", this.onVisible);
  }

  // Where every clip should be now (seconds into its loop).
  target(v) { const d = v.duration || 1; return (((performance.now() - this.t0) / 1000) % d + d) % d; }

  // Signed distance of a clip from the clock, wrapped into (−d/2, d/2].
  drift(v) {
    const d = v.duration || 1;
    let x = v.currentTime - this.target(v);
    x -= d * Math.round(x / d);
    return x;
  }

  tick() {
    if (!this.videos.length || !document.body.contains(this.videos[0])) return this.stop();
    if (document.hidden) return;
    const now = performance.now(), drifts = [];
    for (const v of this.videos) {
      if (v.paused) v.play().catch(() => {});  // moving a video in the page pauses it
      if (v.readyState < 2 || !v.duration) continue;
      const x = this.drift(v);
      drifts.push(x);
      if (Math.abs(x) > this.bigDrift && now - (this.lastSeek.get(v) || -1e9) > this.seekGapMs) {
        this.lastSeek.set(v, now);
        this.stats.seeks++;
        v.playbackRate = 1;
        v.currentTime = this.target(v) + 0.03;  // a seek takes a few ms: land slightly ahead
      } else if (Math.abs(x) > this.frame / 8) {
        v.playbackRate = Math.min(1.33, Math.max(0.75, 1 - 2.5 * x));
      } else if (v.playbackRate !== 1) {
        v.playbackRate = 1;
      }
    }
    if (drifts.length === this.videos.length) {
      this.stats.samples++;
      this.stats.spreads.push(1000 * Math.max(...drifts.map(Math.abs)));
      if (this.stats.spreads.length > 20000) this.stats.spreads.splice(0, 10000);
    }
  }

  // Per-trial playback record (docs/formats.md, "playback").
  report() {
    const s = [...this.stats.spreads].sort((a, b) => a - b);
    const half = 500 * this.frame;
    const dropped = this.videos.reduce((n, v) => n + (this.quality(v).droppedVideoFrames || 0), this.stats.dropped);
    const presented = this.stats.presented.size
      ? [...this.stats.presented.values()].reduce((a, b) => a + b, 0)
      : this.videos.reduce((n, v) => n + (this.quality(v).totalVideoFrames || 0), this.stats.total);
    return {
      clips: this.stats.clips, samples: this.stats.samples,
      spread_max_ms: s.length ? s[s.length - 1] : 0,
      spread_p95_ms: s.length ? s[Math.min(s.length - 1, Math.floor(0.95 * s.length))] : 0,
      in_sync_share: s.length ? s.filter((x) => x <= half).length / s.length : 1,
      seeks: this.stats.seeks, stalls: this.stats.stalls,
      dropped_frames: dropped, presented_frames: presented,
    };
  }
}
