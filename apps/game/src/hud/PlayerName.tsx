/**
 * A player's name with the bot marker when the server says `isBot`. The marker is a CSS-drawn
 * icon (`.is-bot::before`), not an emoji, so it shows on systems without an emoji font, and it
 * comes from the schema, so a human cannot fake it by typing a robot into their name.
 */
export function PlayerName({ name, isBot }: { name: string; isBot: boolean }) {
  return (
    <span className={isBot ? 'player-name is-bot' : 'player-name'}>
      {isBot && <span className="visually-hidden">bot </span>}
      {name}
    </span>
  );
}
