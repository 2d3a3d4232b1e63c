// The one WebSocket of the page: typed send, dispatch of server messages by `type`, and
// reconnection. A lost server is shown at once (`onLink`) and retried with a growing delay; a new
// socket starts a new session, whose Hello redraws the page.
import type { ClientMessage, ServerMessage } from "./protocol";

type Handler = (m: ServerMessage) => void;
export type Link = "connecting" | "open" | "lost";

const RETRY_MS = [250, 500, 1000, 2000, 3000];

export class Connection {
  private ws: WebSocket | null = null;
  private handlers: Handler[] = [];
  private linkHandlers: ((l: Link, detail: string) => void)[] = [];
  private retries = 0;
  open = false;
  link: Link = "connecting";
  /** Sockets opened so far (1 = the first; more after a reconnection). */
  opened = 0;

  constructor(private url: string) { this.connect(); }

  private connect(): void {
    const ws = new WebSocket(this.url);
    this.ws = ws;
    ws.onopen = () => {
      this.open = true;
      this.retries = 0;
      this.opened++;
      this.setLink("open", "");
    };
    ws.onclose = () => {
      if (this.ws !== ws) return;
      const was = this.open;
      this.open = false;
      const delay = RETRY_MS[Math.min(this.retries++, RETRY_MS.length - 1)];
      this.setLink("lost", was ? "connection to the server lost — reconnecting…" : "server not reachable — retrying…");
      window.setTimeout(() => this.connect(), delay);
    };
    ws.onmessage = (ev) => this.emit(JSON.parse(ev.data as string) as ServerMessage);
  }

  private setLink(l: Link, detail: string): void {
    this.link = l;
    for (const h of this.linkHandlers) h(l, detail);
  }

  on(h: Handler): void { this.handlers.push(h); }
  /** Hand a message to the handlers as if the server had sent it (also how tests inject states). */
  emit(m: ServerMessage): void { for (const h of this.handlers) h(m); }
  onLink(h: (l: Link, detail: string) => void): void { this.linkHandlers.push(h); }

  send(m: ClientMessage): void { this.sendRaw(JSON.stringify(m)); }
  /** Raw text (tests use it to send an invalid message). */
  sendRaw(text: string): void { if (this.ws && this.ws.readyState === WebSocket.OPEN) this.ws.send(text); }
}
