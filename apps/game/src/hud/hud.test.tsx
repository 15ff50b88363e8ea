// @vitest-environment jsdom
import { act, render, screen, within } from '@testing-library/react';
import { Profiler } from 'react';
import { describe, expect, it } from 'vitest';
import { leaveMessage } from '../connection/leave-message.js';
import { emptyFrame } from '../frame/frame.js';
import { playersRecord } from '../mirror/state-reader.js';
import { StoreProvider } from '../store/context.js';
import { createGameStore } from '../store/game-store.js';
import { Announcements } from './Announcements.js';
import { ConnectionBanner } from './ConnectionBanner.js';
import { KillFeed } from './KillFeed.js';
import { NetStatus } from './NetStatus.js';
import { RoundEndCard } from './RoundEndCard.js';
import { ScoreBar } from './ScoreBar.js';
import { Scoreboard } from './Scoreboard.js';
import { edgePoint, WorldHud } from './world-hud.js';

describe('HUD', () => {
  it('re-renders the score bar only when a score changes, not on every state patch', () => {
    const store = createGameStore();
    let renders = 0;
    render(
      <StoreProvider store={store}>
        <Profiler id="score" onRender={() => renders++}>
          <ScoreBar />
        </Profiler>
      </StoreProvider>,
    );
    const initial = renders;
    act(() => {
      for (let i = 0; i < 50; i++) {
        // What a patch without score changes does: self health, players re-read unchanged.
        const s = store.getState();
        s.selfChanged({ ...s.self, health: 100 - i });
        s.playersChanged(playersRecord(s.players, []));
      }
    });
    expect(renders).toBe(initial);
    act(() => store.getState().roundChanged({ ...store.getState().round, scores: [12, 3] }));
    expect(renders).toBe(initial + 1);
    expect(screen.getByTestId('score-decla').textContent).toBe('12');
  });

  it('announces the respawn countdown and the round winner', () => {
    const store = createGameStore();
    render(
      <StoreProvider store={store}>
        <Announcements />
      </StoreProvider>,
    );
    act(() =>
      store.setState({
        self: { id: 'me', team: 0, alive: false, health: 0, respawnIn: 4, watching: null },
        players: {
          me: { id: 'me', name: 'me', team: 0, isBot: false, kills: 0, deaths: 1, captures: 0, ping: 0 },
        },
      }),
    );
    expect(screen.getByRole('status').textContent).toBe('Reviving in 4');
    act(() =>
      store.setState({
        self: { ...store.getState().self, watching: 'k' },
        players: {
          ...store.getState().players,
          k: { id: 'k', name: 'Kat', team: 1, isBot: false, kills: 1, deaths: 0, captures: 0, ping: 0 },
        },
      }),
    );
    expect(screen.getByRole('status').textContent).toBe('Reviving in 4 · watching Kat');
    act(() => store.getState().roundChanged({ ...store.getState().round, phase: 'ended', winner: 1 }));
    expect(screen.getByRole('status').textContent).toBe('red won the round');
  });

  it('shows the round-end card with the winner, scores and best players only while ended', () => {
    const store = createGameStore();
    const { container } = render(
      <StoreProvider store={store}>
        <RoundEndCard />
      </StoreProvider>,
    );
    expect(container.textContent).toBe('');
    act(() =>
      store.setState({
        round: {
          number: 2,
          phase: 'ended',
          winner: 0,
          nextRoundIn: 5,
          scores: [1000, 640],
          scoreLimit: 1000,
        },
        players: {
          a: { id: 'a', name: 'Ann', team: 0, isBot: false, kills: 7, deaths: 1, captures: 0, ping: 0 },
          b: { id: 'b', name: 'Bob', team: 1, isBot: true, kills: 9, deaths: 3, captures: 0, ping: 0 },
        },
      }),
    );
    expect(screen.getByRole('heading').textContent).toBe('decla wins');
    expect(container.textContent).toContain('1000 : 640');
    expect(screen.getAllByRole('listitem').map((li) => li.textContent?.split(' —')[0])).toEqual([
      'bot Bob',
      'Ann',
    ]);
    // The bot marker is the CSS icon class from isBot, never an emoji in the name.
    const names = [...container.querySelectorAll('.player-name')];
    expect(names.map((n) => n.classList.contains('is-bot'))).toEqual([true, false]);
    expect(container.textContent).toContain('Next world in 5 s');
  });

  it('places tags over heads and arrows on the screen edge, reusing elements between frames', () => {
    const root = document.createElement('div');
    const hud = new WorldHud(root);
    const frame = emptyFrame();
    frame.view = { x: 0, y: 0, width: 1000, height: 500 };
    const circle = (x: number, y: number, r: number) => ({ x, y, r });
    frame.characters.push({
      id: 'a',
      team: 1,
      isSelf: false,
      alive: true,
      health: 40,
      x: 0,
      y: 0,
      angle: 0,
      circles: [circle(0, 65, 50), circle(-20, 0, 20), circle(20, 0, 20)],
      lookX: 1,
      lookY: 0,
    });
    frame.enemies = [Math.PI / 2];
    const players = {
      a: { id: 'a', name: 'Ann', team: 1, isBot: false, kills: 2, deaths: 1, captures: 0, ping: 0 },
    };
    hud.update(frame, 1000, 500, players, [], 0);
    const tag = root.querySelector<HTMLElement>('.tag');
    expect(tag?.textContent).toContain('Ann');
    expect(tag?.textContent).toContain('2/1');
    expect(tag?.dataset['health']).toBe('40');
    hud.update(frame, 1000, 500, players, [], 0);
    expect(root.querySelector('.tag')).toBe(tag);
    expect(root.querySelector('.tag-name.is-bot')).toBeNull();
    hud.update(frame, 1000, 500, { a: { ...players.a, isBot: true } }, [], 0);
    expect(root.querySelector('.tag-name')?.classList.contains('is-bot')).toBe(true);
    expect(root.querySelectorAll('.arrow[data-kind="enemy"]')).toHaveLength(1);
    frame.characters.length = 0;
    hud.update(frame, 1000, 500, players, [], 0);
    expect(root.querySelector('.tag')).toBeNull();
    const top = edgePoint(Math.PI / 2, 1000, 500, 20);
    expect(top.x).toBeCloseTo(500);
    expect(top.y).toBeCloseTo(20);
  });

  it('shows kills in the feed with team colours and the bot marker', () => {
    const store = createGameStore();
    const { container } = render(
      <StoreProvider store={store}>
        <KillFeed />
      </StoreProvider>,
    );
    expect(container.textContent).toBe('');
    act(() => {
      store.setState({
        players: {
          a: { id: 'a', name: 'Ann', team: 0, isBot: false, kills: 1, deaths: 0, captures: 0, ping: 0 },
          b: { id: 'b', name: 'Dora', team: 1, isBot: true, kills: 0, deaths: 1, captures: 0, ping: 0 },
        },
      });
      store.getState().killed('a', 'b', 'a', 1);
    });
    const item = within(container).getByRole('listitem');
    // A kill reads as one: an icon in the killer's shot colour and "killed".
    expect(item.textContent).toBe('Ann ✸ killed bot Dora');
    expect(item.querySelector('.kill-icon')?.classList.contains('team-decla')).toBe(true);
    expect(item.classList.contains('mine')).toBe(true);
    expect(item.querySelector('.team-decla')?.textContent).toBe('Ann');
    expect(item.querySelector('.team-red .is-bot')).not.toBeNull();
  });

  it('opens the scoreboard while Tab is held and with the button, teams sorted by kills', () => {
    const store = createGameStore();
    render(
      <StoreProvider store={store}>
        <Scoreboard />
      </StoreProvider>,
    );
    const p = (id: string, team: number, kills: number, ping: number) => ({
      id,
      name: id,
      team,
      isBot: ping === 0,
      kills,
      deaths: 1,
      captures: 2,
      ping,
    });
    act(() => {
      store.setState({
        players: { a: p('a', 0, 1, 40), b: p('b', 0, 5, 90), c: p('c', 1, 3, 0) },
        self: { ...store.getState().self, id: 'a' },
      });
    });
    expect(screen.queryByRole('table')).toBeNull();
    act(() => {
      window.dispatchEvent(new KeyboardEvent('keydown', { key: 'Tab' }));
    });
    const [decla, red] = screen.getAllByRole('table');
    const rows = (t: HTMLElement | undefined) =>
      [...(t?.querySelectorAll('tbody tr') ?? [])].map((r) => r.textContent);
    expect(rows(decla)).toEqual(['b51290', 'a11240']);
    expect(rows(red)).toEqual(['bot c312bot']);
    expect(decla?.querySelector('tr.self')?.textContent).toContain('a');
    act(() => {
      window.dispatchEvent(new KeyboardEvent('keyup', { key: 'Tab' }));
    });
    expect(screen.queryByRole('table')).toBeNull();
    act(() => screen.getByRole('button', { name: 'Scores' }).click());
    expect(screen.getAllByRole('table')).toHaveLength(2);
  });

  it('reads out ping, server tick health and a private room', () => {
    const store = createGameStore();
    render(
      <StoreProvider store={store}>
        <NetStatus />
      </StoreProvider>,
    );
    const out = screen.getByTestId('net-status');
    expect(out.textContent).toBe('— ms · server ok');
    act(() => store.getState().netMeasured({ ping: 42, serverLoad: 12 }));
    expect(out.textContent).toBe('42 ms · server ok');
    expect(out.classList.contains('poor')).toBe(false);
    // Green while the lag compensation covers the round trip fully (≤ 150 ms), amber above, red past 250.
    act(() => store.getState().netMeasured({ ping: 150 }));
    expect(out.className).toBe('net-status');
    act(() => store.getState().netMeasured({ ping: 151 }));
    expect(out.className).toBe('net-status poor');
    act(() => store.getState().netMeasured({ ping: 251 }));
    expect(out.className).toBe('net-status bad');
    act(() => store.getState().netMeasured({ ping: 42 }));
    act(() => store.getState().netMeasured({ serverLoad: 95 }));
    expect(out.textContent).toBe('42 ms · server busy');
    expect(out.classList.contains('poor')).toBe(true);
    // A private room says so to everyone the server welcomed into it.
    expect(screen.queryByTestId('private-badge')).toBeNull();
    act(() => store.getState().welcomed(true));
    expect(out.textContent).toBe('Private room · 42 ms · server busy');
    act(() => store.getState().welcomed(false));
    expect(screen.queryByTestId('private-badge')).toBeNull();
  });
});

describe('ConnectionBanner', () => {
  it('says "server restarting" after the server announced a shutdown, and nothing while connected', () => {
    const store = createGameStore();
    render(
      <StoreProvider store={store}>
        <ConnectionBanner />
      </StoreProvider>,
    );
    expect(screen.queryByRole('alert')).toBeNull();
    act(() => store.getState().restarting());
    expect(screen.getByTestId('restarting').textContent).toMatch(/Server restarting/);
    act(() => store.getState().dropped());
    expect(screen.getByTestId('reconnecting').textContent).toMatch(/reconnecting/);
  });

  it('explains a shutdown close (4001) in the lobby', () => {
    expect(leaveMessage(4001)).toMatch(/server is restarting/i);
    expect(leaveMessage(4003)).toMatch(/could not be restored/);
    expect(leaveMessage(4000)).toBe('You left the room (code 4000).');
  });
});
