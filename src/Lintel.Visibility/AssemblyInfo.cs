// The clipper's scratch buffers are stack-allocated per portal; they are always written before they are read,
// so skipping the zero-fill is safe and keeps a traversal cheap.
[module: System.Runtime.CompilerServices.SkipLocalsInit]
