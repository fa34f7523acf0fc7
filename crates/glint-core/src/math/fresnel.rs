//! Fresnel reflectance (temporary; replaced by the full module).
use crate::math::Color;

pub fn dielectric_reflectance(cos_incident: f32, mu1: f32, mu2: f32) -> f32 {
    let cos_i = cos_incident.clamp(0.0, 1.0);
    let eta = mu1 / mu2;
    let sin2_t = eta * eta * (1.0 - cos_i * cos_i);
    if sin2_t >= 1.0 {
        return 1.0;
    }
    let cos_t = (1.0 - sin2_t).sqrt();
    let r_s = (mu1 * cos_i - mu2 * cos_t) / (mu1 * cos_i + mu2 * cos_t);
    let r_p = (mu2 * cos_i - mu1 * cos_t) / (mu2 * cos_i + mu1 * cos_t);
    0.5 * (r_s * r_s + r_p * r_p)
}

pub fn schlick_reflectance(cos_incident: f32, mu1: f32, mu2: f32) -> f32 {
    let mut cos = cos_incident.clamp(0.0, 1.0);
    if mu1 > mu2 {
        let eta = mu1 / mu2;
        let sin2_t = eta * eta * (1.0 - cos * cos);
        if sin2_t >= 1.0 {
            return 1.0;
        }
        cos = (1.0 - sin2_t).sqrt();
    }
    let r0 = ((mu1 - mu2) / (mu1 + mu2)).powi(2);
    r0 + (1.0 - r0) * (1.0 - cos).powi(5)
}

pub fn conductor_reflectance(cos_incident: f32, eta: f32, k: f32) -> f32 {
    let cos = cos_incident.clamp(0.0, 1.0);
    let cos2 = cos * cos;
    let sin2 = 1.0 - cos2;
    let eta2 = eta * eta;
    let k2 = k * k;
    let t0 = eta2 - k2 - sin2;
    let a2b2 = (t0 * t0 + 4.0 * eta2 * k2).sqrt();
    let t1 = a2b2 + cos2;
    let a = (0.5 * (a2b2 + t0)).max(0.0).sqrt();
    let t2 = 2.0 * cos * a;
    let rs = (t1 - t2) / (t1 + t2);
    let t3 = cos2 * a2b2 + sin2 * sin2;
    let t4 = t2 * sin2;
    let rp = rs * (t3 - t4) / (t3 + t4);
    0.5 * (rp + rs)
}

pub fn conductor_reflectance_rgb(cos_incident: f32, n: Color, k: Color, outside_ior: f32) -> Color {
    let n = n.to_array();
    let k = k.to_array();
    Color::new(
        conductor_reflectance(cos_incident, n[0] / outside_ior, k[0] / outside_ior),
        conductor_reflectance(cos_incident, n[1] / outside_ior, k[1] / outside_ior),
        conductor_reflectance(cos_incident, n[2] / outside_ior, k[2] / outside_ior),
    )
}
