/** Standard gravity (m/s²): deep water's dispersion ω² = g·k, the wind sea's spectrum. */
export const GRAVITY_MPS2 = 9.81;
