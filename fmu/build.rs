// Importers dlclose an FMU while the thread that called it lives on; a Rust thread-local
// destructor would then run in unmapped code (../shared/notes/fmi.md). NODELETE keeps the
// library mapped for the process's life.
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
}
