// The library defines <wake-field> on import; this page adds nothing else.
import '../src/index.ts';
