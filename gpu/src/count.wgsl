// The parameters of a kernel over n items that needs nothing else (prepended to its source):
// the count and the row width of the 2-D dispatch (see kernel.rs).

struct Params {
    n: u32,
    row: u32,
    pad0: u32,
    pad1: u32,
}
