<abi-corpus version='2.1' architecture='elf-amd-x86_64'>
  <elf-variable-symbols>
    <elf-symbol name='fdcc_probe_fdcc_abi_version' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_command' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_dof' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_free' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_get_params' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_new' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_reset' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_set_params' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_set_posture' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_set_state' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_set_target_pose' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_set_target_twist' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_set_target_wrench' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_state' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_tare' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_controller_update' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_last_error' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_last_status' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_check_positions' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_dof' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_forward_dynamics' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_forward_kinematics' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_free' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_from_urdf' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_inverse_dynamics' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_jacobian' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_joint_limits' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_joint_name' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_link_pose' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_mass_matrix' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_model_virtual_forward_dynamics' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_params_default' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_params_validate' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_testing_panic_next_update' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='fdcc_probe_fdcc_version' size='8' type='object-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
  </elf-variable-symbols>
  <abi-instr address-size='64' path='/work/main/build/ci/abi/header.c' language='LANG_C11'>
    <type-decl name='char' size-in-bits='8' id='type-id-1'/>
    <type-decl name='double' size-in-bits='64' id='type-id-2'/>
    <array-type-def dimensions='1' type-id='type-id-2' size-in-bits='128' id='type-id-3'>
      <subrange length='2' type-id='type-id-4' id='type-id-5'/>
    </array-type-def>
    <array-type-def dimensions='1' type-id='type-id-2' size-in-bits='192' id='type-id-6'>
      <subrange length='3' type-id='type-id-4' id='type-id-7'/>
    </array-type-def>
    <array-type-def dimensions='1' type-id='type-id-2' size-in-bits='256' id='type-id-8'>
      <subrange length='4' type-id='type-id-4' id='type-id-9'/>
    </array-type-def>
    <array-type-def dimensions='1' type-id='type-id-2' size-in-bits='384' id='type-id-10'>
      <subrange length='6' type-id='type-id-4' id='type-id-11'/>
    </array-type-def>
    <type-decl name='int' size-in-bits='32' id='type-id-12'/>
    <class-decl name='fdcc_params' size-in-bits='4608' is-struct='yes' naming-typedef-id='type-id-13' visibility='default' id='type-id-14'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='link_mass' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='end_effector_mass' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='end_effector_inertia' type-id='type-id-10' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='512'>
        <var-decl name='stiffness' type-id='type-id-10' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='896'>
        <var-decl name='damping' type-id='type-id-10' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1280'>
        <var-decl name='pd_p' type-id='type-id-10' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1664'>
        <var-decl name='pd_d' type-id='type-id-10' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2048'>
        <var-decl name='pd_d_filter_time' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2112'>
        <var-decl name='exact_force_control' type-id='type-id-15' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2144'>
        <var-decl name='hand_frame_control' type-id='type-id-15' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2176'>
        <var-decl name='nullspace_damping' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2240'>
        <var-decl name='internal_rate' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2304'>
        <var-decl name='solver_iterations' type-id='type-id-16' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2368'>
        <var-decl name='error_scale' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2432'>
        <var-decl name='sync_to_measured' type-id='type-id-15' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2496'>
        <var-decl name='resync_tolerance' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2560'>
        <var-decl name='max_period' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2624'>
        <var-decl name='max_joint_velocity' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2688'>
        <var-decl name='max_joint_acceleration' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2752'>
        <var-decl name='tool_mass' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2816'>
        <var-decl name='tool_com' type-id='type-id-6' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='3008'>
        <var-decl name='gravity' type-id='type-id-6' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='3200'>
        <var-decl name='invert_sensor_wrench' type-id='type-id-15' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='3264'>
        <var-decl name='joint_limit_tolerance' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='3328'>
        <var-decl name='nullspace_stiffness' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='3392'>
        <var-decl name='max_cartesian_velocity' type-id='type-id-3' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='3520'>
        <var-decl name='max_spring_wrench' type-id='type-id-3' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='3648'>
        <var-decl name='workspace_min' type-id='type-id-6' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='3840'>
        <var-decl name='workspace_max' type-id='type-id-6' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='4032'>
        <var-decl name='workspace_enabled' type-id='type-id-15' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='4096'>
        <var-decl name='twist_timeout' type-id='type-id-2' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='4160'>
        <var-decl name='tcp_offset' type-id='type-id-17' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='fdcc_pose' size-in-bits='448' is-struct='yes' naming-typedef-id='type-id-17' visibility='default' id='type-id-18'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='position' type-id='type-id-6' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='orientation' type-id='type-id-8' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='fdcc_state' size-in-bits='2368' is-struct='yes' naming-typedef-id='type-id-19' visibility='default' id='type-id-20'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='pose' type-id='type-id-17' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='twist' type-id='type-id-10' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='832'>
        <var-decl name='acceleration' type-id='type-id-10' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1216'>
        <var-decl name='net_wrench' type-id='type-id-10' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1600'>
        <var-decl name='sensor_wrench' type-id='type-id-10' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1984'>
        <var-decl name='control_wrench' type-id='type-id-10' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='fdcc_wrench' size-in-bits='384' is-struct='yes' naming-typedef-id='type-id-21' visibility='default' id='type-id-22'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='force' type-id='type-id-6' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='torque' type-id='type-id-6' visibility='default'/>
      </data-member>
    </class-decl>
    <typedef-decl name='__int32_t' type-id='type-id-12' id='type-id-23'/>
    <typedef-decl name='__uint32_t' type-id='type-id-24' id='type-id-25'/>
    <typedef-decl name='fdcc_controller' type-id='type-id-26' id='type-id-27'/>
    <typedef-decl name='fdcc_model' type-id='type-id-28' id='type-id-29'/>
    <typedef-decl name='fdcc_params' type-id='type-id-14' id='type-id-13'/>
    <typedef-decl name='fdcc_pose' type-id='type-id-18' id='type-id-17'/>
    <typedef-decl name='fdcc_state' type-id='type-id-20' id='type-id-19'/>
    <typedef-decl name='fdcc_status' type-id='type-id-15' id='type-id-30'/>
    <typedef-decl name='fdcc_wrench' type-id='type-id-22' id='type-id-21'/>
    <typedef-decl name='int32_t' type-id='type-id-23' id='type-id-15'/>
    <typedef-decl name='size_t' type-id='type-id-4' id='type-id-31'/>
    <typedef-decl name='uint32_t' type-id='type-id-25' id='type-id-16'/>
    <type-decl name='unsigned int' size-in-bits='32' id='type-id-24'/>
    <type-decl name='unsigned long int' size-in-bits='64' id='type-id-4'/>
    <qualified-type-def type-id='type-id-1' const='yes' id='type-id-32'/>
    <pointer-type-def type-id='type-id-32' size-in-bits='64' id='type-id-33'/>
    <pointer-type-def type-id='type-id-34' size-in-bits='64' id='type-id-35'/>
    <qualified-type-def type-id='type-id-35' const='yes' id='type-id-36'/>
    <pointer-type-def type-id='type-id-33' size-in-bits='64' id='type-id-37'/>
    <qualified-type-def type-id='type-id-2' const='yes' id='type-id-38'/>
    <pointer-type-def type-id='type-id-38' size-in-bits='64' id='type-id-39'/>
    <qualified-type-def type-id='type-id-29' const='yes' id='type-id-40'/>
    <pointer-type-def type-id='type-id-40' size-in-bits='64' id='type-id-41'/>
    <qualified-type-def type-id='type-id-13' const='yes' id='type-id-42'/>
    <pointer-type-def type-id='type-id-42' size-in-bits='64' id='type-id-43'/>
    <qualified-type-def type-id='type-id-17' const='yes' id='type-id-44'/>
    <pointer-type-def type-id='type-id-44' size-in-bits='64' id='type-id-45'/>
    <qualified-type-def type-id='type-id-21' const='yes' id='type-id-46'/>
    <pointer-type-def type-id='type-id-46' size-in-bits='64' id='type-id-47'/>
    <pointer-type-def type-id='type-id-2' size-in-bits='64' id='type-id-48'/>
    <pointer-type-def type-id='type-id-27' size-in-bits='64' id='type-id-49'/>
    <pointer-type-def type-id='type-id-49' size-in-bits='64' id='type-id-50'/>
    <pointer-type-def type-id='type-id-29' size-in-bits='64' id='type-id-51'/>
    <pointer-type-def type-id='type-id-51' size-in-bits='64' id='type-id-52'/>
    <pointer-type-def type-id='type-id-13' size-in-bits='64' id='type-id-53'/>
    <pointer-type-def type-id='type-id-17' size-in-bits='64' id='type-id-54'/>
    <pointer-type-def type-id='type-id-19' size-in-bits='64' id='type-id-55'/>
    <pointer-type-def type-id='type-id-31' size-in-bits='64' id='type-id-56'/>
    <pointer-type-def type-id='type-id-57' size-in-bits='64' id='type-id-58'/>
    <qualified-type-def type-id='type-id-58' const='yes' id='type-id-59'/>
    <pointer-type-def type-id='type-id-60' size-in-bits='64' id='type-id-61'/>
    <qualified-type-def type-id='type-id-61' const='yes' id='type-id-62'/>
    <pointer-type-def type-id='type-id-63' size-in-bits='64' id='type-id-64'/>
    <qualified-type-def type-id='type-id-64' const='yes' id='type-id-65'/>
    <pointer-type-def type-id='type-id-66' size-in-bits='64' id='type-id-67'/>
    <qualified-type-def type-id='type-id-67' const='yes' id='type-id-68'/>
    <pointer-type-def type-id='type-id-69' size-in-bits='64' id='type-id-70'/>
    <qualified-type-def type-id='type-id-70' const='yes' id='type-id-71'/>
    <pointer-type-def type-id='type-id-72' size-in-bits='64' id='type-id-73'/>
    <qualified-type-def type-id='type-id-73' const='yes' id='type-id-74'/>
    <pointer-type-def type-id='type-id-75' size-in-bits='64' id='type-id-76'/>
    <qualified-type-def type-id='type-id-76' const='yes' id='type-id-77'/>
    <pointer-type-def type-id='type-id-78' size-in-bits='64' id='type-id-79'/>
    <qualified-type-def type-id='type-id-79' const='yes' id='type-id-80'/>
    <pointer-type-def type-id='type-id-81' size-in-bits='64' id='type-id-82'/>
    <qualified-type-def type-id='type-id-82' const='yes' id='type-id-83'/>
    <pointer-type-def type-id='type-id-84' size-in-bits='64' id='type-id-85'/>
    <qualified-type-def type-id='type-id-85' const='yes' id='type-id-86'/>
    <pointer-type-def type-id='type-id-87' size-in-bits='64' id='type-id-88'/>
    <qualified-type-def type-id='type-id-88' const='yes' id='type-id-89'/>
    <pointer-type-def type-id='type-id-90' size-in-bits='64' id='type-id-91'/>
    <qualified-type-def type-id='type-id-91' const='yes' id='type-id-92'/>
    <pointer-type-def type-id='type-id-93' size-in-bits='64' id='type-id-94'/>
    <qualified-type-def type-id='type-id-94' const='yes' id='type-id-95'/>
    <pointer-type-def type-id='type-id-96' size-in-bits='64' id='type-id-97'/>
    <qualified-type-def type-id='type-id-97' const='yes' id='type-id-98'/>
    <pointer-type-def type-id='type-id-99' size-in-bits='64' id='type-id-100'/>
    <qualified-type-def type-id='type-id-100' const='yes' id='type-id-101'/>
    <pointer-type-def type-id='type-id-102' size-in-bits='64' id='type-id-103'/>
    <qualified-type-def type-id='type-id-103' const='yes' id='type-id-104'/>
    <pointer-type-def type-id='type-id-105' size-in-bits='64' id='type-id-106'/>
    <qualified-type-def type-id='type-id-106' const='yes' id='type-id-107'/>
    <pointer-type-def type-id='type-id-108' size-in-bits='64' id='type-id-109'/>
    <qualified-type-def type-id='type-id-109' const='yes' id='type-id-110'/>
    <pointer-type-def type-id='type-id-111' size-in-bits='64' id='type-id-112'/>
    <qualified-type-def type-id='type-id-112' const='yes' id='type-id-113'/>
    <pointer-type-def type-id='type-id-114' size-in-bits='64' id='type-id-115'/>
    <qualified-type-def type-id='type-id-115' const='yes' id='type-id-116'/>
    <pointer-type-def type-id='type-id-117' size-in-bits='64' id='type-id-118'/>
    <qualified-type-def type-id='type-id-118' const='yes' id='type-id-119'/>
    <pointer-type-def type-id='type-id-120' size-in-bits='64' id='type-id-121'/>
    <qualified-type-def type-id='type-id-121' const='yes' id='type-id-122'/>
    <pointer-type-def type-id='type-id-123' size-in-bits='64' id='type-id-124'/>
    <qualified-type-def type-id='type-id-124' const='yes' id='type-id-125'/>
    <pointer-type-def type-id='type-id-126' size-in-bits='64' id='type-id-127'/>
    <qualified-type-def type-id='type-id-127' const='yes' id='type-id-128'/>
    <pointer-type-def type-id='type-id-129' size-in-bits='64' id='type-id-130'/>
    <qualified-type-def type-id='type-id-130' const='yes' id='type-id-131'/>
    <pointer-type-def type-id='type-id-132' size-in-bits='64' id='type-id-133'/>
    <qualified-type-def type-id='type-id-133' const='yes' id='type-id-134'/>
    <pointer-type-def type-id='type-id-135' size-in-bits='64' id='type-id-136'/>
    <qualified-type-def type-id='type-id-136' const='yes' id='type-id-137'/>
    <pointer-type-def type-id='type-id-138' size-in-bits='64' id='type-id-139'/>
    <qualified-type-def type-id='type-id-139' const='yes' id='type-id-140'/>
    <pointer-type-def type-id='type-id-141' size-in-bits='64' id='type-id-142'/>
    <qualified-type-def type-id='type-id-142' const='yes' id='type-id-143'/>
    <class-decl name='fdcc_controller' is-struct='yes' visibility='default' is-declaration-only='yes' id='type-id-26'/>
    <class-decl name='fdcc_model' is-struct='yes' visibility='default' is-declaration-only='yes' id='type-id-28'/>
    <type-decl name='void' id='type-id-144'/>
    <var-decl name='fdcc_probe_fdcc_abi_version' type-id='type-id-137' mangled-name='fdcc_probe_fdcc_abi_version' visibility='default' elf-symbol-id='fdcc_probe_fdcc_abi_version'/>
    <var-decl name='fdcc_probe_fdcc_controller_command' type-id='type-id-125' mangled-name='fdcc_probe_fdcc_controller_command' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_command'/>
    <var-decl name='fdcc_probe_fdcc_controller_dof' type-id='type-id-134' mangled-name='fdcc_probe_fdcc_controller_dof' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_dof'/>
    <var-decl name='fdcc_probe_fdcc_controller_free' type-id='type-id-140' mangled-name='fdcc_probe_fdcc_controller_free' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_free'/>
    <var-decl name='fdcc_probe_fdcc_controller_get_params' type-id='type-id-128' mangled-name='fdcc_probe_fdcc_controller_get_params' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_get_params'/>
    <var-decl name='fdcc_probe_fdcc_controller_new' type-id='type-id-68' mangled-name='fdcc_probe_fdcc_controller_new' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_new'/>
    <var-decl name='fdcc_probe_fdcc_controller_reset' type-id='type-id-110' mangled-name='fdcc_probe_fdcc_controller_reset' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_reset'/>
    <var-decl name='fdcc_probe_fdcc_controller_set_params' type-id='type-id-116' mangled-name='fdcc_probe_fdcc_controller_set_params' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_set_params'/>
    <var-decl name='fdcc_probe_fdcc_controller_set_posture' type-id='type-id-110' mangled-name='fdcc_probe_fdcc_controller_set_posture' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_set_posture'/>
    <var-decl name='fdcc_probe_fdcc_controller_set_state' type-id='type-id-104' mangled-name='fdcc_probe_fdcc_controller_set_state' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_set_state'/>
    <var-decl name='fdcc_probe_fdcc_controller_set_target_pose' type-id='type-id-119' mangled-name='fdcc_probe_fdcc_controller_set_target_pose' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_set_target_pose'/>
    <var-decl name='fdcc_probe_fdcc_controller_set_target_twist' type-id='type-id-107' mangled-name='fdcc_probe_fdcc_controller_set_target_twist' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_set_target_twist'/>
    <var-decl name='fdcc_probe_fdcc_controller_set_target_wrench' type-id='type-id-122' mangled-name='fdcc_probe_fdcc_controller_set_target_wrench' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_set_target_wrench'/>
    <var-decl name='fdcc_probe_fdcc_controller_state' type-id='type-id-131' mangled-name='fdcc_probe_fdcc_controller_state' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_state'/>
    <var-decl name='fdcc_probe_fdcc_controller_tare' type-id='type-id-101' mangled-name='fdcc_probe_fdcc_controller_tare' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_tare'/>
    <var-decl name='fdcc_probe_fdcc_controller_update' type-id='type-id-113' mangled-name='fdcc_probe_fdcc_controller_update' visibility='default' elf-symbol-id='fdcc_probe_fdcc_controller_update'/>
    <var-decl name='fdcc_probe_fdcc_last_error' type-id='type-id-36' mangled-name='fdcc_probe_fdcc_last_error' visibility='default' elf-symbol-id='fdcc_probe_fdcc_last_error'/>
    <var-decl name='fdcc_probe_fdcc_last_status' type-id='type-id-62' mangled-name='fdcc_probe_fdcc_last_status' visibility='default' elf-symbol-id='fdcc_probe_fdcc_last_status'/>
    <var-decl name='fdcc_probe_fdcc_model_check_positions' type-id='type-id-80' mangled-name='fdcc_probe_fdcc_model_check_positions' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_check_positions'/>
    <var-decl name='fdcc_probe_fdcc_model_dof' type-id='type-id-89' mangled-name='fdcc_probe_fdcc_model_dof' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_dof'/>
    <var-decl name='fdcc_probe_fdcc_model_forward_dynamics' type-id='type-id-77' mangled-name='fdcc_probe_fdcc_model_forward_dynamics' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_forward_dynamics'/>
    <var-decl name='fdcc_probe_fdcc_model_forward_kinematics' type-id='type-id-86' mangled-name='fdcc_probe_fdcc_model_forward_kinematics' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_forward_kinematics'/>
    <var-decl name='fdcc_probe_fdcc_model_free' type-id='type-id-143' mangled-name='fdcc_probe_fdcc_model_free' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_free'/>
    <var-decl name='fdcc_probe_fdcc_model_from_urdf' type-id='type-id-65' mangled-name='fdcc_probe_fdcc_model_from_urdf' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_from_urdf'/>
    <var-decl name='fdcc_probe_fdcc_model_inverse_dynamics' type-id='type-id-77' mangled-name='fdcc_probe_fdcc_model_inverse_dynamics' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_inverse_dynamics'/>
    <var-decl name='fdcc_probe_fdcc_model_jacobian' type-id='type-id-83' mangled-name='fdcc_probe_fdcc_model_jacobian' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_jacobian'/>
    <var-decl name='fdcc_probe_fdcc_model_joint_limits' type-id='type-id-95' mangled-name='fdcc_probe_fdcc_model_joint_limits' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_joint_limits'/>
    <var-decl name='fdcc_probe_fdcc_model_joint_name' type-id='type-id-92' mangled-name='fdcc_probe_fdcc_model_joint_name' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_joint_name'/>
    <var-decl name='fdcc_probe_fdcc_model_link_pose' type-id='type-id-71' mangled-name='fdcc_probe_fdcc_model_link_pose' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_link_pose'/>
    <var-decl name='fdcc_probe_fdcc_model_mass_matrix' type-id='type-id-83' mangled-name='fdcc_probe_fdcc_model_mass_matrix' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_mass_matrix'/>
    <var-decl name='fdcc_probe_fdcc_model_virtual_forward_dynamics' type-id='type-id-74' mangled-name='fdcc_probe_fdcc_model_virtual_forward_dynamics' visibility='default' elf-symbol-id='fdcc_probe_fdcc_model_virtual_forward_dynamics'/>
    <var-decl name='fdcc_probe_fdcc_params_default' type-id='type-id-59' mangled-name='fdcc_probe_fdcc_params_default' visibility='default' elf-symbol-id='fdcc_probe_fdcc_params_default'/>
    <var-decl name='fdcc_probe_fdcc_params_validate' type-id='type-id-98' mangled-name='fdcc_probe_fdcc_params_validate' visibility='default' elf-symbol-id='fdcc_probe_fdcc_params_validate'/>
    <var-decl name='fdcc_probe_fdcc_testing_panic_next_update' type-id='type-id-101' mangled-name='fdcc_probe_fdcc_testing_panic_next_update' visibility='default' elf-symbol-id='fdcc_probe_fdcc_testing_panic_next_update'/>
    <var-decl name='fdcc_probe_fdcc_version' type-id='type-id-36' mangled-name='fdcc_probe_fdcc_version' visibility='default' elf-symbol-id='fdcc_probe_fdcc_version'/>
    <function-decl name='fdcc_abi_version' visibility='default' binding='global' size-in-bits='64'>
      <return type-id='type-id-16'/>
    </function-decl>
    <function-decl name='fdcc_version' visibility='default' binding='global' size-in-bits='64'>
      <return type-id='type-id-33'/>
    </function-decl>
    <function-decl name='fdcc_params_default' visibility='default' binding='global' size-in-bits='64'>
      <return type-id='type-id-13'/>
    </function-decl>
    <function-decl name='fdcc_params_validate' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-43'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_new' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-43'/>
      <parameter type-id='type-id-50'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_free' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <return type-id='type-id-144'/>
    </function-decl>
    <function-decl name='fdcc_controller_dof' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-56'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_reset' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_set_state' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_set_posture' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_set_params' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-43'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_get_params' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-53'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_set_target_pose' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-45'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_set_target_wrench' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-47'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_set_target_twist' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-15'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_tare' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_update' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-47'/>
      <parameter type-id='type-id-2'/>
      <parameter type-id='type-id-48'/>
      <parameter type-id='type-id-48'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_command' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-48'/>
      <parameter type-id='type-id-48'/>
      <parameter type-id='type-id-31'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_controller_state' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-55'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_testing_panic_next_update' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-49'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_model_from_urdf' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-52'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_model_free' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-51'/>
      <return type-id='type-id-144'/>
    </function-decl>
    <function-decl name='fdcc_model_dof' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-56'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_model_joint_limits' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-48'/>
      <parameter type-id='type-id-48'/>
      <parameter type-id='type-id-48'/>
      <parameter type-id='type-id-48'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_model_check_positions' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-2'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_model_joint_name' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-37'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_model_forward_kinematics' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-54'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_model_link_pose' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-54'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_model_jacobian' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-48'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_model_mass_matrix' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-48'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_model_inverse_dynamics' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-48'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_model_forward_dynamics' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-48'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_model_virtual_forward_dynamics' visibility='default' binding='global' size-in-bits='64'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-43'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-47'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-48'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='fdcc_last_error' visibility='default' binding='global' size-in-bits='64'>
      <return type-id='type-id-33'/>
    </function-decl>
    <function-decl name='fdcc_last_status' visibility='default' binding='global' size-in-bits='64'>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-type size-in-bits='64' id='type-id-57'>
      <return type-id='type-id-13'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-34'>
      <return type-id='type-id-33'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-60'>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-63'>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-52'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-66'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-43'/>
      <parameter type-id='type-id-50'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-69'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-54'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-72'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-33'/>
      <parameter type-id='type-id-43'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-47'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-48'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-75'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-48'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-78'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-2'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-81'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-48'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-84'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-54'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-87'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-56'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-90'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-37'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-93'>
      <parameter type-id='type-id-41'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-48'/>
      <parameter type-id='type-id-48'/>
      <parameter type-id='type-id-48'/>
      <parameter type-id='type-id-48'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-96'>
      <parameter type-id='type-id-43'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-99'>
      <parameter type-id='type-id-49'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-102'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-105'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-15'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-108'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-111'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-39'/>
      <parameter type-id='type-id-31'/>
      <parameter type-id='type-id-47'/>
      <parameter type-id='type-id-2'/>
      <parameter type-id='type-id-48'/>
      <parameter type-id='type-id-48'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-114'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-43'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-117'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-45'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-120'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-47'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-123'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-48'/>
      <parameter type-id='type-id-48'/>
      <parameter type-id='type-id-31'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-126'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-53'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-129'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-55'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-132'>
      <parameter type-id='type-id-49'/>
      <parameter type-id='type-id-56'/>
      <return type-id='type-id-30'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-135'>
      <return type-id='type-id-16'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-138'>
      <parameter type-id='type-id-49'/>
      <return type-id='type-id-144'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-141'>
      <parameter type-id='type-id-51'/>
      <return type-id='type-id-144'/>
    </function-type>
  </abi-instr>
</abi-corpus>
