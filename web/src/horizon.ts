// The attitude indicator (artificial horizon) of the HUD: sky over ground, the horizon line
// rotated by the roll and shifted by the pitch (a fixed number of pixels per degree), a pitch
// ladder every 10°, and the fixed aircraft symbol in the middle. Drawn on a 2D canvas.
const PX_PER_DEG = 1.6;

export class Horizon {
  readonly canvas: HTMLCanvasElement;
  private ctx: CanvasRenderingContext2D;
  /** Roll and pitch last drawn, degrees (tests compare them with the state). */
  drawn = { roll: NaN, pitch: NaN };

  constructor(size = 110) {
    this.canvas = document.createElement("canvas");
    this.canvas.id = "horizon";
    this.canvas.width = this.canvas.height = size;
    this.ctx = this.canvas.getContext("2d")!;
  }

  draw(rollDeg: number, pitchDeg: number): void {
    const c = this.ctx, s = this.canvas.width, h = s / 2;
    this.drawn = { roll: rollDeg, pitch: pitchDeg };
    c.save();
    c.clearRect(0, 0, s, s);
    c.beginPath(); c.arc(h, h, h - 1, 0, 2 * Math.PI); c.clip();
    c.translate(h, h);
    c.rotate((-rollDeg * Math.PI) / 180); // the horizon turns against the roll
    c.translate(0, pitchDeg * PX_PER_DEG); // nose up: the horizon moves down
    c.fillStyle = "#6f9fd8"; c.fillRect(-2 * s, -2 * s, 4 * s, 2 * s);
    c.fillStyle = "#9a7b4f"; c.fillRect(-2 * s, 0, 4 * s, 2 * s);
    c.strokeStyle = "#fff"; c.lineWidth = 1.5;
    c.beginPath(); c.moveTo(-2 * s, 0); c.lineTo(2 * s, 0); c.stroke();
    c.lineWidth = 1; c.fillStyle = "#fff"; c.font = "9px system-ui";
    for (let d = -30; d <= 30; d += 10) {
      if (d === 0) continue;
      const y = -d * PX_PER_DEG, w = 12;
      c.beginPath(); c.moveTo(-w, y); c.lineTo(w, y); c.stroke();
      c.fillText(String(d), w + 2, y + 3);
    }
    c.restore();
    c.strokeStyle = "#ffcc00"; c.lineWidth = 3; // the aircraft symbol, fixed
    c.beginPath(); c.moveTo(h - 30, h); c.lineTo(h - 10, h); c.lineTo(h - 5, h + 5); c.moveTo(h + 30, h);
    c.lineTo(h + 10, h); c.lineTo(h + 5, h + 5); c.stroke();
    c.fillStyle = "#ffcc00"; c.fillRect(h - 2, h - 2, 4, 4);
    c.strokeStyle = "#333"; c.lineWidth = 1; c.beginPath(); c.arc(h, h, h - 1, 0, 2 * Math.PI); c.stroke();
  }
}
