// The wave operator: the report's spring columns. Each column accelerates toward the mean of its
// four neighbours, a = k·(mean − h) with k = 4c²/dx², which is the 2-D wave equation on the
// five-point Laplacian. Returns the new vertical velocity before damping (symplectic Euler: the
// height is then advanced with this new velocity).
//
// This chunk is the one seam for the wave physics: a dispersive operator (iWave's vertical
// derivative kernel, say) replaces this file and its uniforms, and nothing else changes —
// forcing, scrolling, sponge, spray and rendering stay as they are. It may fetch a wider stencil
// around `src` with fetchState().
uniform float uWaveK; // c²·dt/dx² (1/s·s = dimensionless per step, times metres of height → m/s)

float waveVelocity(ivec2 src, vec4 c, vec4 xp, vec4 xn, vec4 zp, vec4 zn) {
  float laplacian = (xp.r + xn.r + zp.r + zn.r) - 4.0 * c.r;
  return c.g + uWaveK * laplacian;
}
