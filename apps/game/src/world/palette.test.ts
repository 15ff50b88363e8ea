import { ownerOf } from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import { NEUTRAL_RGB, ownershipColor, TEAM_RGB } from './palette.js';

describe('planet colours', () => {
  it('are neutral green near 0.5 and the team colour when fully owned', () => {
    expect(ownershipColor(0.55)).toEqual([...NEUTRAL_RGB]);
    expect(ownershipColor(0)).toEqual([...TEAM_RGB[0]]);
    expect(ownershipColor(1)).toEqual([...TEAM_RGB[1]]);
    expect(ownerOf(0.45)).toBe(-1);
    expect(ownerOf(0.2)).toBe(0);
    expect(ownerOf(0.8)).toBe(1);
  });

  it('tint toward the owner as the hold grows', () => {
    const half = ownershipColor(0.2);
    expect(half[2]).toBeGreaterThan(NEUTRAL_RGB[2]);
    expect(half[2]).toBeLessThan(TEAM_RGB[0][2]);
  });
});
