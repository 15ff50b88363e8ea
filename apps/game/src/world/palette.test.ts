import { ownerOf } from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import { BACKGROUND_BOTTOM, BACKGROUND_TOP, NEUTRAL_RGB, ownershipColor, TEAM_RGB } from './palette.js';

describe('palette', () => {
  it('derives its byte colours from game-core (the reference facts)', () => {
    expect(TEAM_RGB).toEqual([
      [0x40, 0x69, 0xa5],
      [0xd1, 0x56, 0x52],
    ]);
    expect(NEUTRAL_RGB).toEqual([82, 165, 64]);
    expect([BACKGROUND_TOP, BACKGROUND_BOTTOM]).toEqual(['rgb(90, 38, 43)', 'rgb(43, 39, 73)']);
  });
});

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
