//! The MRA CBF-QP safety filter (paper eq. 12).
