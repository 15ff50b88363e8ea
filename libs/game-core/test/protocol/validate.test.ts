import { describe, expect, it } from 'vitest';
import { ClientMessageSchemas, InputMessageSchema, PlayerNameSchema } from '../../src/protocol/schemas.js';
import {
  validateClientStats,
  validateInput,
  validateJoinOptions,
  validateName,
  validateView,
  validateWith,
} from '../../src/protocol/validate.js';

const goodInput = { seq: 1, moveX: 0.5, moveY: -1, aimX: 1, aimY: 0, shoot: true };

/** The error of a name that must be refused (fails the test when it is accepted). */
function refusal(name: unknown): string {
  const result = validateName(name);
  if (result.ok) throw new Error(`accepted ${JSON.stringify(name)}`);
  return result.error;
}

describe('validateName: length', () => {
  it('accepts 1–20 characters after trimming, counting code points', () => {
    expect(validateName('  Ada ')).toEqual({ ok: true, value: 'Ada' });
    expect(validateName('x')).toEqual({ ok: true, value: 'x' });
    expect(validateName('x'.repeat(20)).ok).toBe(true);
    expect(validateName('🤖'.repeat(20)).ok).toBe(true);
  });

  it('refuses empty, blank, too long and non-string names', () => {
    expect(refusal('')).toBe('name must be 1–20 characters');
    expect(refusal('   ')).toBe('name must be 1–20 characters');
    expect(refusal('x'.repeat(21))).toBe('name must be 1–20 characters');
    expect(refusal('🤖'.repeat(21))).toBe('name must be 1–20 characters');
    expect(refusal(42)).toBe('name must be a string');
    expect(refusal(undefined)).toBe('name must be a string');
  });

  it('counts after NFC normalisation, so precomposed and decomposed letters are one character', () => {
    const decomposed = 'e\u0301'.repeat(20);
    const result = validateName(decomposed);
    expect(result).toEqual({ ok: true, value: '\u00e9'.repeat(20) });
  });
});

describe('validateName: invisible and line-breaking characters', () => {
  it.each([
    ['NUL', '\u0000'],
    ['line feed', '\n'],
    ['DEL', '\u007f'],
    ['C1 control', '\u0085'],
    ['zero-width space', '\u200b'],
    ['zero-width joiner', '\u200d'],
    ['right-to-left override', '\u202e'],
    ['first strong isolate', '\u2068'],
    ['line separator U+2028', '\u2028'],
    ['paragraph separator U+2029', '\u2029'],
    ['Arabic letter mark U+061C', '\u061c'],
    ['byte order mark U+FEFF', '\ufeff'],
    ['word joiner U+2060', '\u2060'],
    ['function application U+2061', '\u2061'],
    ['invisible times U+2062', '\u2062'],
    ['invisible separator U+2063', '\u2063'],
    ['invisible plus U+2064', '\u2064'],
    ['Hangul filler U+3164', '\u3164'],
    ['halfwidth Hangul filler U+FFA0', '\uffa0'],
    ['Hangul choseong filler U+115F', '\u115f'],
    ['soft hyphen', '\u00ad'],
    ['language tag U+E0001', '\u{e0001}'],
    ['tag space U+E0020', '\u{e0020}'],
    ['tag letter a U+E0061', '\u{e0061}'],
    ['cancel tag U+E007F', '\u{e007f}'],
    ['lone surrogate', '\ud800'],
  ])('refuses %s inside a name', (_label, char) => {
    expect(refusal(`ab${char}cd`)).toBe(
      'name must not contain control, invisible or line-breaking characters',
    );
  });

  it('refuses a name made only of an invisible character that trimming keeps', () => {
    expect(refusal('\u3164\u3164')).toMatch(/invisible/);
    expect(refusal('\u2060')).toMatch(/invisible/);
  });

  it('keeps ordinary letters of other scripts, emoji and inner spaces', () => {
    for (const name of ['Zoë', 'Łukasz', 'مريم', '한글', 'नमस्ते', 'ดาว', 'Ada Lovelace', '❤️🔥']) {
      expect(validateName(name), name).toEqual({ ok: true, value: name.normalize('NFC') });
    }
  });
});

describe('validateName: stacked combining marks', () => {
  it('accepts up to 2 marks on one base character', () => {
    expect(validateName('a\u0301').ok).toBe(true);
    // x has no precomposed form with these, so both marks stay after NFC.
    expect(validateName('x\u0323\u0302')).toEqual({ ok: true, value: 'x\u0323\u0302' });
    expect(validateName('a\u0301b\u0301\u0300').ok).toBe(true);
  });

  it('refuses 3 or more marks in a row', () => {
    expect(refusal('x\u0301\u0302\u0303')).toBe('name must not stack more than 2 combining marks');
    expect(refusal(`Z${'\u0336\u0337\u0338'.repeat(3)}`)).toBe(
      'name must not stack more than 2 combining marks',
    );
  });
});

describe('validateJoinOptions', () => {
  it('reads playerName and drops other keys', () => {
    expect(validateJoinOptions({ playerName: ' Bo ', extra: 1 })).toEqual({
      ok: true,
      value: { playerName: 'Bo' },
    });
  });

  it('refuses what is not an object or has a bad name, naming the field', () => {
    expect(validateJoinOptions(null)).toEqual({
      ok: false,
      error: 'join options must be an object with a playerName',
    });
    expect(validateJoinOptions([]).ok).toBe(false);
    expect(validateJoinOptions({ playerName: 'a\u2029b' })).toEqual({
      ok: false,
      error: 'playerName must not contain control, invisible or line-breaking characters',
    });
  });
});

describe('validateInput', () => {
  it('accepts a well-formed input, drops extra keys and floors seq', () => {
    expect(validateInput({ ...goodInput, junk: 'x' })).toEqual({ ok: true, value: { frames: [goodInput] } });
    expect(validateInput({ ...goodInput, seq: 7.9 })).toEqual({
      ok: true,
      value: { frames: [{ ...goodInput, seq: 7 }] },
    });
  });

  it('takes an optional view tick and a whole, positive shot id', () => {
    const frame = { ...goodInput, viewTick: 1234.5, shot: 9 };
    expect(validateInput(frame)).toEqual({ ok: true, value: { frames: [frame] } });
    expect(validateInput({ ...goodInput, shot: 0 })).toEqual({
      ok: false,
      error: 'shot must be within [1, 4294967295]',
    });
    expect(validateInput({ ...goodInput, shot: 1.5 }).ok).toBe(false);
    expect(validateInput({ ...goodInput, viewTick: -1 }).ok).toBe(false);
  });

  it('accepts 1–3 frames per message and names the bad frame', () => {
    const frames = [goodInput, { ...goodInput, seq: 2 }, { ...goodInput, seq: 3 }];
    expect(validateInput({ frames })).toEqual({ ok: true, value: { frames } });
    expect(validateInput({ frames: frames.slice(0, 1), junk: 1 })).toEqual({
      ok: true,
      value: { frames: frames.slice(0, 1) },
    });
    expect(validateInput({ frames: [] })).toEqual({ ok: false, error: 'frames must hold 1–3 frames' });
    expect(validateInput({ frames: [...frames, { ...goodInput, seq: 4 }] })).toEqual({
      ok: false,
      error: 'frames must hold 1–3 frames',
    });
    expect(validateInput({ frames: [goodInput, { ...goodInput, moveX: 2 }] })).toEqual({
      ok: false,
      error: 'frames.1.moveX must be within [-1, 1]',
    });
    expect(validateInput({ frames: 'x' })).toEqual({
      ok: false,
      error: 'frames must be an array of input frames',
    });
  });

  it.each([
    ['not an object', 'input', 'input must be an object'],
    ['NaN move', { ...goodInput, moveX: Number.NaN }, 'moveX must be a finite number'],
    ['infinite aim', { ...goodInput, aimY: Number.POSITIVE_INFINITY }, 'aimY must be a finite number'],
    ['move out of range', { ...goodInput, moveY: 1.5 }, 'moveY must be within [-1, 1]'],
    ['string number', { ...goodInput, moveX: '0.5' }, 'moveX must be a finite number'],
    ['missing shoot', { ...goodInput, shoot: undefined }, 'shoot must be a boolean'],
    ['numeric shoot', { ...goodInput, shoot: 1 }, 'shoot must be a boolean'],
    ['negative seq', { ...goodInput, seq: -1 }, 'seq must be within [0, 4294967295]'],
    ['array', [1, 2, 3], 'input must be an object'],
  ])('rejects %s', (_label, message, error) => {
    expect(validateInput(message)).toEqual({ ok: false, error });
  });

  it('does not let __proto__ through to the value', () => {
    const message = JSON.parse(
      '{"__proto__":{"polluted":1},"seq":1,"moveX":0,"moveY":0,"aimX":1,"aimY":0,"shoot":false}',
    );
    const result = validateInput(message);
    expect(result.ok).toBe(true);
    if (result.ok)
      expect(Object.keys(result.value.frames[0] ?? {}).sort()).toEqual([
        'aimX',
        'aimY',
        'moveX',
        'moveY',
        'seq',
        'shoot',
      ]);
    expect(({} as Record<string, unknown>)['polluted']).toBeUndefined();
  });
});

describe('validateView and validateClientStats', () => {
  it('check ranges and completeness', () => {
    expect(validateView({ width: 3840, height: 2160 }).ok).toBe(true);
    expect(validateView({ width: 0, height: 2160 })).toEqual({
      ok: false,
      error: 'width must be within [1, 100000]',
    });
    expect(validateView({ width: 1e9, height: 1 }).ok).toBe(false);
    expect(validateClientStats({ fps: 60, distanceScale: 0.5, lightsScale: 1 }).ok).toBe(true);
    expect(validateClientStats({ fps: -1, distanceScale: 0.5, lightsScale: 1 }).ok).toBe(false);
    expect(validateClientStats({ fps: 60, distanceScale: 0.5 })).toEqual({
      ok: false,
      error: 'lightsScale must be a finite number',
    });
  });
});

describe('schemas', () => {
  it('are Standard Schemas, usable by Colyseus onMessage(type, schema, handler)', () => {
    for (const schema of Object.values(ClientMessageSchemas)) {
      expect(schema['~standard'].version).toBe(1);
      expect(schema['~standard'].vendor).toBe('zod');
    }
    const result = InputMessageSchema['~standard'].validate(goodInput);
    expect(result).toEqual({ value: { frames: [goodInput] } });
  });

  it('validateWith names the field, or the label at the top level', () => {
    expect(validateWith(ClientMessageSchemas.view, { width: 1 })).toEqual({
      ok: false,
      error: 'height must be a finite number',
    });
    expect(validateWith(PlayerNameSchema, '', 'playerName')).toEqual({
      ok: false,
      error: 'playerName must be 1–20 characters',
    });
    expect(validateWith(PlayerNameSchema, '')).toEqual({ ok: false, error: 'must be 1–20 characters' });
  });
});
