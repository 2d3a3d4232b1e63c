// The one WebSocket of the session: typed send, dispatch of server messages by `type`.
import type { ClientMessage, ServerMessage } from "./protocol";

type Handler = (m: ServerMessage) => void;

export class Connection {
  private ws: WebSocket;
  private handlers: Handler[] = [];
  open = false;

  constructor(url: string) {
    this.ws = new WebSocket(url);
    this.ws.onopen = () => { this.open = true; };
    this.ws.onclose = () => {
      this.open = false;
      this.emit({ type: "error", field: "connection", message: "connection to the server closed — reload the page" });
    };
    this.ws.onmessage = (ev) => this.emit(JSON.parse(ev.data as string) as ServerMessage);
  }

  on(h: Handler): void { this.handlers.push(h); }
  private emit(m: ServerMessage): void { for (const h of this.handlers) h(m); }

  send(m: ClientMessage): void { this.sendRaw(JSON.stringify(m)); }
  /** Raw text (tests use it to send an invalid message). */
  sendRaw(text: string): void { if (this.ws.readyState === WebSocket.OPEN) this.ws.send(text); }
}
