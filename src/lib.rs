//! triwheel
