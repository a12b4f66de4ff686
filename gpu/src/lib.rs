//! `vzorek-gpu`: the vzorek crate's sampling in WGSL (`gpu/vzorek.wgsl`,
//! `gpu/vzorek_tables.wgsl`) and the harness that checks it against the Rust crate on a real
//! GPU driver (lavapipe in CI).
//!
//! The WGSL modules are the product; this crate only carries them ([`VZOREK_WGSL`],
//! [`VZOREK_TABLES_WGSL`]), runs compute shaders over them ([`Gpu`]), compares their outputs
//! with the crate ([`parity`]) and draws the side-by-side picture of `docs/gpu-points.png`
//! ([`points`]).

use std::borrow::Cow;

use wgpu::util::DeviceExt;

pub mod parity;
pub mod points;

/// `gpu/vzorek.wgsl` as written, with its `#define_import_path vzorek` header (for naga_oil /
/// Bevy).
pub const VZOREK_WGSL_MODULE: &str = include_str!("../vzorek.wgsl");

/// `gpu/vzorek_tables.wgsl` as written, with its naga_oil header lines.
pub const VZOREK_TABLES_WGSL_MODULE: &str = include_str!("../vzorek_tables.wgsl");

/// `gpu/vzorek.wgsl` ready to prepend to a plain WGSL shader (the naga_oil directive lines
/// removed; nothing else changes).
pub static VZOREK_WGSL: std::sync::LazyLock<String> =
    std::sync::LazyLock::new(|| plain_wgsl(VZOREK_WGSL_MODULE));

/// `gpu/vzorek_tables.wgsl` ready to append after [`VZOREK_WGSL`] and a declaration of
/// `var<storage, read> vz_tables: array<u32>`.
pub static VZOREK_TABLES_WGSL: std::sync::LazyLock<String> =
    std::sync::LazyLock::new(|| plain_wgsl(VZOREK_TABLES_WGSL_MODULE));

/// The WGSL text of a naga_oil module without its preprocessor lines (`#define_import_path`,
/// `#import`), which plain WGSL does not have.
pub fn plain_wgsl(module: &str) -> String {
    module
        .lines()
        .map(|line| {
            let trimmed = line.trim_start();
            if trimmed.starts_with("#define_import_path") || trimmed.starts_with("#import") {
                ""
            } else {
                line
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The bindings every test kernel has, then both modules: `input` (binding 0), `output`
/// (binding 1), `vz_tables` (binding 2), all in group 0.
pub fn kernel_prelude() -> String {
    format!(
        "@group(0) @binding(0) var<storage, read> input: array<u32>;\n\
         @group(0) @binding(1) var<storage, read_write> output: array<u32>;\n\
         @group(0) @binding(2) var<storage, read> vz_tables: array<u32>;\n\
         {}\n{}\n",
        *VZOREK_WGSL, *VZOREK_TABLES_WGSL
    )
}

/// A full compute shader: [`kernel_prelude`], then `main` running `body` for every
/// `i < count` (`i` is the invocation index).
pub fn kernel_source(count: u32, body: &str) -> String {
    format!(
        "{}\n@compute @workgroup_size(64)\nfn main(@builtin(global_invocation_id) gid: vec3<u32>) {{\n\
         let i = gid.x + gid.y * 4194304u;\n    if (i >= {count}u) {{ return; }}\n{body}\n}}\n",
        kernel_prelude()
    )
}

/// Parses and validates WGSL with naga (wgpu's shader translator), as wgpu does before it
/// compiles a shader: the error text, or the module.
pub fn validate_wgsl(source: &str) -> Result<naga::Module, String> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| e.emit_to_string(source))?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    )
    .validate(&module)
    .map_err(|e| e.emit_to_string(source))?;
    Ok(module)
}

/// A wgpu device on the first adapter of the Vulkan backend (or the backends named by
/// `WGPU_BACKEND`), for running compute kernels.
pub struct Gpu {
    device: wgpu::Device,
    queue: wgpu::Queue,
    info: wgpu::AdapterInfo,
    layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
}

impl Gpu {
    /// The device, or why there is none (no adapter: in CI that is a failure, see
    /// `.ci/gpu.sh`).
    pub fn new() -> Result<Gpu, String> {
        let backends = wgpu::Backends::from_env().unwrap_or(wgpu::Backends::VULKAN);
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends,
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        });
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: None,
            ..Default::default()
        }))
        .map_err(|e| format!("no GPU adapter on backends {backends:?}: {e}"))?;
        let info = adapter.get_info();
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("vzorek-gpu"),
            required_limits: adapter.limits(),
            ..Default::default()
        }))
        .map_err(|e| format!("no device on {}: {e}", info.name))?;
        let entry = |binding, read_only| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Storage { read_only },
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("vzorek-gpu kernel"),
            entries: &[entry(0, true), entry(1, false), entry(2, true)],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("vzorek-gpu kernel"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        Ok(Gpu {
            device,
            queue,
            info,
            layout,
            pipeline_layout,
        })
    }

    /// The adapter's name and driver, e.g. `llvmpipe (LLVM 15.0.6, 256 bits) (llvmpipe, Vulkan)`.
    pub fn adapter_name(&self) -> String {
        format!(
            "{} ({}, {:?})",
            self.info.name, self.info.driver, self.info.backend
        )
    }

    /// Runs `body` (see [`kernel_source`]) for `count` invocations over `input` and `tables`,
    /// and returns the `output_words` words of `output`, which start zeroed.
    ///
    /// # Panics
    /// If the kernel does not validate or the device reports an error: a harness failure.
    pub fn run(
        &self,
        body: &str,
        count: u32,
        input: &[u32],
        tables: &[u32],
        output_words: usize,
    ) -> Vec<u32> {
        let source = kernel_source(count, body);
        if let Err(e) = validate_wgsl(&source) {
            panic!("kernel does not validate:\n{e}");
        }
        self.run_shader(
            wgpu::ShaderSource::Wgsl(Cow::Owned(source)),
            count,
            input,
            tables,
            output_words,
        )
    }

    /// Runs the entry point `main` of `source` (with [`kernel_prelude`]'s three bindings, group
    /// 0, workgroups of 64, `global_invocation_id.x + 4194304 · .y` the invocation index) for
    /// `count` invocations, as [`run`](Self::run) does.
    ///
    /// # Panics
    /// If the device reports an error.
    pub fn run_shader(
        &self,
        source: wgpu::ShaderSource<'_>,
        count: u32,
        input: &[u32],
        tables: &[u32],
        output_words: usize,
    ) -> Vec<u32> {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let module = self
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("vzorek-gpu kernel"),
                source,
            });
        let pipeline = self
            .device
            .create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some("vzorek-gpu kernel"),
                layout: Some(&self.pipeline_layout),
                module: &module,
                entry_point: Some("main"),
                compilation_options: Default::default(),
                cache: None,
            });
        // Storage bindings may not be empty.
        let nonempty = |words: &[u32]| -> Vec<u8> {
            let mut bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
            if bytes.is_empty() {
                bytes.extend_from_slice(&[0; 4]);
            }
            bytes
        };
        let storage = |label, bytes: &[u8], usage| {
            self.device
                .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some(label),
                    contents: bytes,
                    usage,
                })
        };
        let input_buffer = storage("input", &nonempty(input), wgpu::BufferUsages::STORAGE);
        let tables_buffer = storage("tables", &nonempty(tables), wgpu::BufferUsages::STORAGE);
        let output_bytes = nonempty(&vec![0u32; output_words]);
        let output_buffer = storage(
            "output",
            &output_bytes,
            wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        );
        let readback = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: output_bytes.len() as u64,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("vzorek-gpu kernel"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: input_buffer.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: output_buffer.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: tables_buffer.as_entire_binding(),
                },
            ],
        });
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: None });
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: None,
                timestamp_writes: None,
            });
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &bind_group, &[]);
            // 64 invocations per group; rows of 65 536 groups (4 194 304 invocations).
            let groups = count.div_ceil(64).max(1);
            let (x, y) = if groups > 65_536 {
                (65_536, groups.div_ceil(65_536))
            } else {
                (groups, 1)
            };
            pass.dispatch_workgroups(x, y, 1);
        }
        encoder.copy_buffer_to_buffer(&output_buffer, 0, &readback, 0, output_bytes.len() as u64);
        self.queue.submit([encoder.finish()]);
        readback.map_async(wgpu::MapMode::Read, .., |result| {
            result.expect("mapping the readback buffer")
        });
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .expect("waiting for the kernel");
        if let Some(error) = pollster::block_on(scope.pop()) {
            panic!("wgpu reported an error: {error}");
        }
        let bytes = readback
            .get_mapped_range(..)
            .expect("reading the readback buffer");
        let words: Vec<u32> = bytes
            .chunks_exact(4)
            .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .take(output_words)
            .collect();
        drop(bytes);
        readback.unmap();
        words
    }
}
