//! `fields!`: a file's fields declared as constants of [`Field`](crate::base::field::Field),
//! with a list of them all.

/// Declares fields as constants, and a list of them all in order (`fields! { LIST; A = {
/// … }; … }`).
#[macro_export]
macro_rules! fields {
    ($list:ident; $($(#[$m:meta])* $id:ident = { $($body:tt)* };)*) => {
        $($(#[$m])* pub const $id: $crate::base::field::Field = $crate::base::field::Field {
            $($body)* ..$crate::base::field::Field::BLANK
        };)*
        /// These fields, in the order the reference lists them.
        pub const $list: &[&$crate::base::field::Field] = &[$(&$id),*];
    };
}
