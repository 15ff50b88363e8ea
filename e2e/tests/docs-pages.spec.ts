import { expect, test, waitForReady } from '../support/docs-server.js';

// Every page the sidebar links to (guides, the home page, the benchmark) plus the API reference
// loads without console errors; demos have their own spec that also checks their pixels.

test('home page lists every guide and demo in the navigation', async ({ page, docs }) => {
  await page.goto(docs.url(''));
  await waitForReady(page);
  await expect(page.locator('h1').first()).toHaveText('three-sdf2d');
  const links = await page
    .locator('nav a[href^="#/"]')
    .evaluateAll((as) => as.map((a) => a.getAttribute('href')));
  expect(links.filter((l) => l?.startsWith('#/guide/')).length).toBeGreaterThanOrEqual(5);
  expect(links.filter((l) => l?.startsWith('#/demo/')).length).toBeGreaterThanOrEqual(7);
  expect(links).toContain('#/benchmark');
});

test('every guide loads and has a heading', async ({ page, docs }) => {
  await page.goto(docs.url(''));
  await waitForReady(page);
  const guides = await page
    .locator('nav a[href^="#/guide/"]')
    .evaluateAll((as) => as.map((a) => a.getAttribute('href') ?? ''));
  for (const href of guides) {
    // A fresh load per guide so each one starts from an empty console and its own URL.
    await page.goto(docs.url(href));
    await waitForReady(page);
    await expect(page.locator('article h1'), href).toHaveCount(1);
    expect((await page.locator('article').textContent())?.length, href).toBeGreaterThan(1000);
  }
});

test('unknown routes show a not-found page', async ({ page, docs }) => {
  await page.goto(docs.url('#/no/such/page'));
  await expect(page.locator('h1')).toHaveText('Not found');
});

test('the API reference is part of the site and covers both libraries', async ({ page, docs }) => {
  await page.goto(docs.url('api/index.html'));
  await expect(page).toHaveTitle(/three-sdf2d/);
  // The sidebar is collapsed at the test's small viewport: attached is enough.
  await expect(page.locator('a[href$="modules/three-sdf2d.html"]').first()).toBeAttached();
  await expect(page.locator('a[href$="modules/react-sdf2d.html"]').first()).toBeAttached();
  const symbols = {
    'three-sdf2d': ['SdfRenderer', 'defineShape', 'runAnimation'],
    'react-sdf2d': ['SdfScene'],
  };
  for (const [name, expected] of Object.entries(symbols)) {
    await page.goto(docs.url(`api/modules/${name}.html`));
    await expect(page.locator('h1').first()).toContainText(name);
    for (const symbol of expected)
      await expect(page.locator(`a:text-is("${symbol}")`).first()).toBeAttached();
  }
});

test('the API reference links API.md as a rendered page, not a Markdown download', async ({ page, docs }) => {
  await page.goto(docs.url('api/modules/three-sdf2d.html'));
  const link = page.locator('.tsd-panel a:text-is("API.md"), .col-content a:text-is("API.md")').first();
  await expect(link).toBeAttached();
  expect(await link.getAttribute('href')).toMatch(/\.html$/);
  // Following it opens a page (a download would never navigate) whose content is API.md's.
  await Promise.all([page.waitForURL(/documents\/.*\.html$/), link.click()]);
  await expect(page.locator('h1, h2').filter({ hasText: 'three-sdf2d API' }).first()).toBeVisible();
  await expect(page.locator('table').first()).toBeVisible();
});

test('links inside the guides point at pages that exist', async ({ page, docs, request }) => {
  await page.goto(docs.url(''));
  await waitForReady(page);
  const pages = new Set(
    await page.locator('nav a[href^="#/"]').evaluateAll((as) => as.map((a) => a.getAttribute('href') ?? '')),
  );
  const guides = [...pages].filter((href) => href.startsWith('#/guide/'));
  for (const guide of ['#/', ...guides]) {
    await page.goto(docs.url(guide));
    await waitForReady(page);
    const hrefs = await page
      .locator('article a')
      .evaluateAll((as) => as.map((a) => a.getAttribute('href') ?? ''));
    for (const href of hrefs) {
      if (href.startsWith('#/')) expect(pages.has(href) || href === '#/', `${guide} → ${href}`).toBe(true);
      else if (href.startsWith('api/')) {
        expect((await request.get(docs.url(href))).status(), `${guide} → ${href}`).toBe(200);
      }
    }
  }
});
