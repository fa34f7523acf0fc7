use glam::Vec3A;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Sub};

/// Linear RGB radiance or reflectance. A separate type from [`Vec3A`] so a colour is never
/// mistaken for a direction; the arithmetic is per channel. `Zeroable` (all bits zero is
/// black, which bytemuck's derive checks field by field) lets a film come from zeroed pages.
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Zeroable)]
pub struct Color(Vec3A);

impl Color {
    pub const BLACK: Self = Self(Vec3A::ZERO);
    pub const WHITE: Self = Self(Vec3A::ONE);

    #[inline]
    pub const fn new(red: f32, green: f32, blue: f32) -> Self {
        Self(Vec3A::new(red, green, blue))
    }

    #[inline]
    pub const fn gray(value: f32) -> Self {
        Self(Vec3A::splat(value))
    }

    #[inline]
    pub fn red(self) -> f32 {
        self.0.x
    }

    #[inline]
    pub fn green(self) -> f32 {
        self.0.y
    }

    #[inline]
    pub fn blue(self) -> f32 {
        self.0.z
    }

    #[inline]
    pub fn to_array(self) -> [f32; 3] {
        self.0.to_array()
    }

    #[inline]
    pub fn from_array(rgb: [f32; 3]) -> Self {
        Self(Vec3A::from_array(rgb))
    }

    /// The largest channel: a colour weight is "zero" when this is zero.
    #[inline]
    pub fn max_channel(self) -> f32 {
        self.0.max_element()
    }

    #[inline]
    pub fn is_black(self) -> bool {
        self.0.cmple(Vec3A::ZERO).all()
    }

    #[inline]
    pub fn is_finite(self) -> bool {
        self.0.is_finite()
    }

    /// Rec. 709 / sRGB relative luminance (ITU-R BT.709 primaries).
    #[inline]
    pub fn luminance(self) -> f32 {
        0.2126 * self.0.x + 0.7152 * self.0.y + 0.0722 * self.0.z
    }
}

impl Add for Color {
    type Output = Self;
    #[inline]
    fn add(self, other: Self) -> Self {
        Self(self.0 + other.0)
    }
}

impl AddAssign for Color {
    #[inline]
    fn add_assign(&mut self, other: Self) {
        self.0 += other.0;
    }
}

impl Sub for Color {
    type Output = Self;
    #[inline]
    fn sub(self, other: Self) -> Self {
        Self(self.0 - other.0)
    }
}

impl Mul for Color {
    type Output = Self;
    #[inline]
    fn mul(self, other: Self) -> Self {
        Self(self.0 * other.0)
    }
}

impl MulAssign for Color {
    #[inline]
    fn mul_assign(&mut self, other: Self) {
        self.0 *= other.0;
    }
}

impl Mul<f32> for Color {
    type Output = Self;
    #[inline]
    fn mul(self, scale: f32) -> Self {
        Self(self.0 * scale)
    }
}

impl Mul<Color> for f32 {
    type Output = Color;
    #[inline]
    fn mul(self, color: Color) -> Color {
        Color(color.0 * self)
    }
}

impl Div<f32> for Color {
    type Output = Self;
    #[inline]
    fn div(self, divisor: f32) -> Self {
        Self(self.0 / divisor)
    }
}
