// What every full-word hash shares (values in [0, 2^32)): the gradient sets
// read its leading bits, which are its best-mixed ones.
// Needs: ng_hash() from the hash's own template, included just before.

// floor(v * 2^k / 2^32): the leading k bits.
uint ng_hash_top(uint v, uint k) { return v >> (32u - k); }

uint ng_hash_index(uint v, uint k) { return ng_hash_top(v, k); }
