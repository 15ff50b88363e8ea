import { expect, test, waitForReady } from '../support/fixtures.js';
import { renderGi, rgbAt, saveGi } from '../support/gi.js';

// GI image quality: smooth light inside solid shapes, no dark spots at the view's edges.

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-gi/'));
  await waitForReady(page);
});

const luminance = ([r, g, b]: number[]) => 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;

test('a solid block lit from one side is lit smoothly inside: no stripes, no ridge along its diagonals', async ({
  page,
}, info) => {
  const image = await renderGi(page, 'block', { width: 320, height: 200 });
  await saveGi(info, 'block', image, 2);
  // Steps between neighbouring pixels inside the block (55–145 × 17–73, 5 units in from its faces),
  // along rows and columns crossing its diagonals: the nearest edge's light jumped there.
  let step = 0;
  let where = '';
  const at = (x: number, y: number) => luminance(rgbAt(image, x, y));
  for (const y of [25, 35, 45, 55, 65])
    for (let x = 60; x < 140; x += 0.5) {
      const s = Math.abs(at(x + 0.5, y) - at(x, y));
      if (s > step) [step, where] = [s, `row ${y} at x=${x}`];
    }
  for (const x of [62, 75, 90, 110, 125, 138])
    for (let y = 22; y < 68; y += 0.5) {
      const s = Math.abs(at(x, y + 0.5) - at(x, y));
      if (s > step) [step, where] = [s, `column ${x} at y=${y}`];
    }
  console.log(`largest step ${step.toFixed(2)} (${where})`);
  // Lit from the left: the left part is brighter than the right part, and the light fades smoothly.
  const [left, middle, right] = [at(62, 45), at(100, 45), at(138, 45)];
  console.log(`left ${left.toFixed(1)} middle ${middle.toFixed(1)} right ${right.toFixed(1)}`);
  expect(step, where).toBeLessThan(6);
  // Measured 79.2 / 75.2 / 29.1: the far side keeps well under half of the lit side's light.
  expect(left).toBeGreaterThan(40);
  expect(middle).toBeLessThan(left + 1);
  expect(right).toBeLessThan(middle);
  expect(right).toBeLessThan(0.5 * left);
  // Past the lit face's rim (the fill carries the face's own light 1–3 probe spacings in: it peaks
  // near x = 70) the light only fades toward the far side: no bright band on the way.
  let rise = 0;
  for (let x = 72; x < 138; x += 2) rise = Math.max(rise, at(x + 2, 45) - at(x, 45));
  expect(rise).toBeLessThan(0.5);
});

test('no dark spot at the view’s edge beside a bright emitter (upper rays starting inside it are merged)', async ({
  page,
}, info) => {
  const room = await renderGi(page, 'room');
  await saveGi(info, 'room-edge', room);
  // The left column beside the emitter (at x = 20, r = 8) against the column a few units in.
  let worst = 1;
  let where = 0;
  for (let y = 34; y <= 66; y += 1) {
    const ratio = luminance(rgbAt(room, 0.5, y)) / luminance(rgbAt(room, 4, y));
    if (ratio < worst) [worst, where] = [ratio, y];
  }
  console.log(`edge ratio ${worst.toFixed(3)} at y=${where}`);
  expect(worst, `y=${where}`).toBeGreaterThan(0.8);
});

test('nothing moving, nothing flickers: consecutive frames with bounce light agree within one level', async ({
  page,
}) => {
  // Each render starts afresh, so frames 10 and 11 of one scene are consecutive frames.
  const settings = { giBounce: 0.8 };
  const a = await renderGi(page, 'block', { settings, frames: 10 });
  const b = await renderGi(page, 'block', { settings, frames: 11 });
  let worst = 0;
  for (let i = 0; i < a.data.length; i++)
    if (i % 4 !== 3) worst = Math.max(worst, Math.abs(a.data[i]! - b.data[i]!));
  expect(worst).toBeLessThanOrEqual(1);
});

test('with bounce light the closed room stays dark too (rays starting inside a wall do not pass its light)', async ({
  page,
}) => {
  const room = await renderGi(page, 'room', { settings: { giBounce: 0.8 }, frames: 8 });
  expect(luminance(rgbAt(room, 50, 50))).toBeGreaterThan(80);
  let brightest = 0;
  for (let y = 24; y <= 76; y += 2)
    for (let x = 76; x <= 124; x += 2) brightest = Math.max(brightest, luminance(rgbAt(room, x, y)));
  // An upper cascade's ray starting inside a wall near its lit face read that face's light as
  // bounce: 22 levels inside the room. What is left (4 of 255) comes from the pre-averaged upper
  // rays (four directions share one value), not from a wall's inside.
  expect(brightest).toBeLessThan(6);
});
