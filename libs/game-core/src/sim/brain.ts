// A bot's memory lives on its Character; here, not in bots.ts, so character.ts needs no rules module.

/** What a bot is doing, per the decla.red rule table. */
export type BotMode = 'home' | 'flee' | 'chase' | 'conquer' | 'wander';

/** A bot's memory between decisions. */
export interface BotBrain {
  mode: BotMode;
  /** Seconds until the next rule evaluation / shooting consideration. */
  decideIn: number;
  shootIn: number;
  goalX: number;
  goalY: number;
  /** Chased character (its position is followed between decisions). */
  targetId: string | null;
}
