//! Force closure: Nguyen's two-contact test (eq. 7–8), the rigorous positive-span test, Ferrari–Canny epsilon quality.
