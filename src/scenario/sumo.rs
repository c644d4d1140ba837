//! SUMO importer (under construction).
