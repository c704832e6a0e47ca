/** Character codes the OBJ scanner and number reader compare against. */
export const CH_LF = 10;
export const CH_CR = 13;
export const CH_SPACE = 32;
export const CH_HASH = 35;
export const CH_PLUS = 43;
export const CH_MINUS = 45;
export const CH_DOT = 46;
export const CH_SLASH = 47;
export const CH_0 = 48;
export const CH_9 = 57;
export const CH_E = 69;
export const CH_BACKSLASH = 92;
export const CH_e = 101;
export const CH_BOM = 0xfeff;
