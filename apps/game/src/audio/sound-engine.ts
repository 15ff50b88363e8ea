import { eventGain } from './loudness.js';

/** Minor-ish chord roots (Hz) the ambient music walks through, 8 s each. */
const CHORDS: readonly (readonly number[])[] = [
  [110, 164.81, 220, 261.63],
  [98, 146.83, 196, 246.94],
  [87.31, 130.81, 174.61, 220],
  [98, 146.83, 196, 233.08],
];
const CHORD_SECONDS = 8;

/**
 * Sound effects and music synthesised with Web Audio (no assets). The context starts on the first
 * user gesture (browsers require it); every method is a no-op without Web Audio.
 */
export class SoundEngine {
  private ctx: AudioContext | null = null;
  private master: GainNode | null = null;
  private musicBus: GainNode | null = null;
  private noise: AudioBuffer | null = null;
  private musicTimer: ReturnType<typeof setInterval> | null = null;
  private chordIndex = 0;
  soundOn = true;
  musicOn = true;

  /** Creates or resumes the context; call from a click/touch handler. */
  unlock(): void {
    const Ctor = globalThis.AudioContext;
    if (!Ctor) return;
    if (!this.ctx) {
      this.ctx = new Ctor();
      this.master = this.ctx.createGain();
      this.master.connect(this.ctx.destination);
      this.musicBus = this.ctx.createGain();
      this.musicBus.gain.value = 0;
      this.musicBus.connect(this.master);
      this.noise = this.makeNoise(this.ctx);
    }
    void this.ctx.resume().catch(() => undefined);
    this.apply();
  }

  /** Applies the settings: sound off silences everything, music off only the music. */
  configure(sound: boolean, music: boolean): void {
    this.soundOn = sound;
    this.musicOn = music;
    this.apply();
  }

  private apply(): void {
    const ctx = this.ctx;
    if (!ctx || !this.master || !this.musicBus) return;
    this.master.gain.setTargetAtTime(this.soundOn ? 0.8 : 0, ctx.currentTime, 0.05);
    const playMusic = this.soundOn && this.musicOn;
    this.musicBus.gain.setTargetAtTime(playMusic ? 0.12 : 0, ctx.currentTime, 0.5);
    if (playMusic && !this.musicTimer) {
      this.playChord();
      this.musicTimer = setInterval(() => this.playChord(), CHORD_SECONDS * 1000);
    } else if (!playMusic && this.musicTimer) {
      clearInterval(this.musicTimer);
      this.musicTimer = null;
    }
  }

  /** A shot: a falling square blip, louder for stronger shots. */
  shoot(strength: number, distance = 0): void {
    this.blip('square', 880, 220, 0.12, eventGain(strength, distance) * 0.35);
  }

  /** A hit: a noise burst and a low thump, volume by damage. */
  hit(damage: number, distance = 0): void {
    const gain = eventGain(damage, distance);
    this.blip('sine', 160, 50, 0.25, gain);
    this.burst(0.15, gain * 0.5);
  }

  /** A UI click. */
  click(): void {
    this.blip('triangle', 660, 660, 0.05, 0.25);
  }

  /** A planet changed hands or a "+1": a soft two-note chime. */
  chime(gain = 0.3): void {
    this.blip('sine', 880, 880, 0.2, gain);
    this.blip('sine', 1320, 1320, 0.3, gain * 0.6, 0.08);
  }

  private blip(
    type: OscillatorType,
    from: number,
    to: number,
    seconds: number,
    gain: number,
    delay = 0,
  ): void {
    const ctx = this.ctx;
    if (!ctx || !this.master || !this.soundOn || gain <= 0) return;
    const t = ctx.currentTime + delay;
    const osc = ctx.createOscillator();
    const env = ctx.createGain();
    osc.type = type;
    osc.frequency.setValueAtTime(from, t);
    osc.frequency.exponentialRampToValueAtTime(Math.max(1, to), t + seconds);
    env.gain.setValueAtTime(gain, t);
    env.gain.exponentialRampToValueAtTime(0.0001, t + seconds);
    osc.connect(env).connect(this.master);
    osc.start(t);
    osc.stop(t + seconds + 0.02);
  }

  private burst(seconds: number, gain: number): void {
    const ctx = this.ctx;
    if (!ctx || !this.master || !this.noise || !this.soundOn || gain <= 0) return;
    const src = ctx.createBufferSource();
    src.buffer = this.noise;
    const filter = ctx.createBiquadFilter();
    filter.type = 'lowpass';
    filter.frequency.value = 1200;
    const env = ctx.createGain();
    const t = ctx.currentTime;
    env.gain.setValueAtTime(gain, t);
    env.gain.exponentialRampToValueAtTime(0.0001, t + seconds);
    src.connect(filter).connect(env).connect(this.master);
    src.start(t);
    src.stop(t + seconds);
  }

  /** One chord of the ambient pad: detuned saws through a slow low-pass, long attack and release. */
  private playChord(): void {
    const ctx = this.ctx;
    if (!ctx || !this.musicBus) return;
    const chord = CHORDS[this.chordIndex++ % CHORDS.length] as readonly number[];
    const t = ctx.currentTime;
    const filter = ctx.createBiquadFilter();
    filter.type = 'lowpass';
    filter.frequency.setValueAtTime(400, t);
    filter.frequency.linearRampToValueAtTime(900, t + CHORD_SECONDS / 2);
    filter.frequency.linearRampToValueAtTime(400, t + CHORD_SECONDS);
    filter.connect(this.musicBus);
    for (const f of chord) {
      for (const detune of [-7, 7]) {
        const osc = ctx.createOscillator();
        const env = ctx.createGain();
        osc.type = 'sawtooth';
        osc.frequency.value = f;
        osc.detune.value = detune;
        env.gain.setValueAtTime(0, t);
        env.gain.linearRampToValueAtTime(0.08, t + 2);
        env.gain.setValueAtTime(0.08, t + CHORD_SECONDS - 1);
        env.gain.linearRampToValueAtTime(0, t + CHORD_SECONDS + 1.5);
        osc.connect(env).connect(filter);
        osc.start(t);
        osc.stop(t + CHORD_SECONDS + 1.6);
      }
    }
  }

  private makeNoise(ctx: AudioContext): AudioBuffer {
    const buffer = ctx.createBuffer(1, Math.floor(ctx.sampleRate * 0.5), ctx.sampleRate);
    const data = buffer.getChannelData(0);
    for (let i = 0; i < data.length; i++) data[i] = Math.random() * 2 - 1;
    return buffer;
  }

  dispose(): void {
    if (this.musicTimer) clearInterval(this.musicTimer);
    this.musicTimer = null;
    void this.ctx?.close().catch(() => undefined);
    this.ctx = null;
  }
}
