import customShapes from './custom-shapes.md';
import gettingStartedReact from './getting-started-react.md';
import gettingStartedThree from './getting-started-three.md';
import globalIllumination from './global-illumination.md';
import hosting from './hosting.md';
import lights from './lights.md';
import netcode from './netcode.md';
import performance from './performance.md';

/** A Markdown guide, rendered to HTML at build time. */
export interface Guide {
  readonly id: string;
  readonly title: string;
  readonly html: string;
}

export const guides: readonly Guide[] = [
  { id: 'three', title: 'Getting started: three.js', html: gettingStartedThree },
  { id: 'react', title: 'Getting started: React', html: gettingStartedReact },
  { id: 'lights', title: 'Lights', html: lights },
  { id: 'custom', title: 'Custom shapes and lights', html: customShapes },
  { id: 'gi', title: 'Global illumination', html: globalIllumination },
  { id: 'performance', title: 'Performance tuning', html: performance },
  { id: 'hosting', title: 'Hosting the game server', html: hosting },
  { id: 'netcode', title: 'Netcode', html: netcode },
];
