//! Contact patches on curved surfaces (parry): sample points, unit normals into the object, pressure weights (Hertz eq. 14–15, Winkler eq. 16).
