pub fn b() { crate::stages::a::a(); }
