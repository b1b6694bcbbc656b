name: &S [*S]
